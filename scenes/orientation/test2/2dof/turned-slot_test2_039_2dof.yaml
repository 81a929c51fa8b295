# turned-slot_test2_039: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`. The 2-DoF twin.
# turned-slot seed 2000044: agent_radius=0.140 bar=1.159x0.141 aspect=8.220 slot=0.187x0.830 yaw=0.246 room=3.630
# INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): a stick whose centre is in the goal (0.100 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 14.095 deg from the wall, >= 25 deg off the axis
name: turned-slot_test2_039_2dof
bounds: [-1.965, -2.795, 1.965, 1.965]
robot: robots/disc_agent_r140.urdf
agent_start: [0.884, 1.191]
object: {name: bar, shape: {box: [1.159, 0.141, 0.100]}, start: [0.264, -0.128, -0.246], mass: 0.3}
goal: {center: [-0.463, -1.965], size: [0.187, 0.100]}
obstacles:
  - {shape: {box: [3.830, 0.100, 0.300]}, pose: [0.000, 1.865]}
  - {shape: {box: [0.100, 3.630, 0.300]}, pose: [-1.865, -0.000]}
  - {shape: {box: [0.100, 3.630, 0.300]}, pose: [1.865, -0.000]}
  - {shape: {box: [1.359, 0.930, 0.300]}, pose: [-1.236, -2.280]}
  - {shape: {box: [2.285, 0.930, 0.300]}, pose: [0.773, -2.280]}
  - {shape: {box: [0.187, 0.100, 0.300]}, pose: [-0.463, -2.695]}
