# turned-slot_test3_062: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`. The 2-DoF twin.
# turned-slot seed 3000066: agent_radius=0.120 bar=0.605x0.080 aspect=7.562 slot=0.120x0.523 yaw=-0.350 room=2.550
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.070 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 20.054 deg from the wall, >= 25 deg off the axis
name: turned-slot_test3_062_2dof
bounds: [-1.425, -1.948, 1.425, 1.425]
robot: robots/disc_agent_r120.urdf
agent_start: [0.826, -0.152]
object: {name: bar, shape: {box: [0.605, 0.080, 0.100]}, start: [0.000, 0.718, -0.350], mass: 0.3}
goal: {center: [0.278, -1.395], size: [0.120, 0.100]}
obstacles:
  - {shape: {box: [2.750, 0.100, 0.300]}, pose: [-0.000, 1.325]}
  - {shape: {box: [0.100, 2.550, 0.300]}, pose: [1.325, -0.000]}
  - {shape: {box: [0.100, 2.550, 0.300]}, pose: [-1.325, -0.000]}
  - {shape: {box: [1.037, 0.623, 0.300]}, pose: [0.857, -1.587]}
  - {shape: {box: [1.593, 0.623, 0.300]}, pose: [-0.579, -1.587]}
  - {shape: {box: [0.120, 0.100, 0.300]}, pose: [0.278, -1.848]}
