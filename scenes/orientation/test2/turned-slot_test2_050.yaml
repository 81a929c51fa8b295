# turned-slot_test2_050: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000057: agent_radius=0.110 bar=0.728x0.122 aspect=5.967 slot=0.174x0.605 yaw=-0.713 room=2.844
# feasible by reference: reference: a way with grasp end+, 19 yaw step(s) of 2.5 deg (grid 0.020 m, 11717875 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.091 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 40.852 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 19 yaw step(s) of 2.5 deg (grid 0.020 m, 11717875 nodes expanded)
name: turned-slot_test2_050
bounds: [-1.572, -2.177, 1.572, 1.572]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [1.018, 0.117]
object: {name: bar, shape: {box: [0.728, 0.122, 0.100]}, start: [-0.092, 0.178, 0.713], mass: 0.3}
goal: {center: [0.470, -1.563], size: [0.174, 0.100]}
obstacles:
  - {shape: {box: [3.044, 0.100, 0.300]}, pose: [0.000, 1.472]}
  - {shape: {box: [0.100, 2.844, 0.300]}, pose: [-1.472, -0.000]}
  - {shape: {box: [0.100, 2.844, 0.300]}, pose: [1.472, -0.000]}
  - {shape: {box: [1.905, 0.705, 0.300]}, pose: [-0.570, -1.775]}
  - {shape: {box: [0.965, 0.705, 0.300]}, pose: [1.039, -1.775]}
  - {shape: {box: [0.174, 0.100, 0.300]}, pose: [0.470, -2.077]}
