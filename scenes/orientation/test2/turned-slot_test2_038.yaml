# turned-slot_test2_038: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000043: agent_radius=0.140 bar=1.143x0.138 aspect=8.283 slot=0.192x0.821 yaw=0.913 room=3.362
# feasible by reference: reference: a way with grasp side+ +0.25L, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 4252155 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.099 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 52.311 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 4252155 nodes expanded)
name: turned-slot_test2_038
bounds: [-1.831, -2.652, 1.831, 1.831]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-0.537, 1.099]
object: {name: bar, shape: {box: [1.143, 0.138, 0.100]}, start: [1.045, -0.175, -0.913], mass: 0.3}
goal: {center: [-0.478, -1.830], size: [0.192, 0.100]}
obstacles:
  - {shape: {box: [3.562, 0.100, 0.300]}, pose: [0.000, 1.731]}
  - {shape: {box: [0.100, 3.362, 0.300]}, pose: [-1.731, -0.000]}
  - {shape: {box: [0.100, 3.362, 0.300]}, pose: [1.731, -0.000]}
  - {shape: {box: [1.207, 0.921, 0.300]}, pose: [-1.178, -2.141]}
  - {shape: {box: [2.163, 0.921, 0.300]}, pose: [0.700, -2.141]}
  - {shape: {box: [0.192, 0.100, 0.300]}, pose: [-0.478, -2.552]}
