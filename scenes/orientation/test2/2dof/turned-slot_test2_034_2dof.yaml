# turned-slot_test2_034: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000039: agent_radius=0.170 bar=0.623x0.087 aspect=7.161 slot=0.131x0.536 yaw=-0.639 room=2.566
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.074 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 36.612 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_034_2dof
bounds: [-1.433, -1.433, 1.433, 1.969]
robot: robots/disc_agent_r170.urdf
agent_start: [0.515, 0.567]
object: {name: bar, shape: {box: [0.623, 0.087, 0.100]}, start: [0.124, 0.025, -0.639], mass: 0.3}
goal: {center: [-0.570, 1.407], size: [0.131, 0.100]}
obstacles:
  - {shape: {box: [2.766, 0.100, 0.300]}, pose: [0.000, -1.333]}
  - {shape: {box: [0.100, 2.566, 0.300]}, pose: [-1.333, 0.000]}
  - {shape: {box: [0.100, 2.566, 0.300]}, pose: [1.333, 0.000]}
  - {shape: {box: [0.748, 0.636, 0.300]}, pose: [-1.009, 1.601]}
  - {shape: {box: [1.888, 0.636, 0.300]}, pose: [0.439, 1.601]}
  - {shape: {box: [0.131, 0.100, 0.300]}, pose: [-0.570, 1.869]}
