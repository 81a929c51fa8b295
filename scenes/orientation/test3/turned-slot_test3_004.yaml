# turned-slot_test3_004: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000004: agent_radius=0.230 bar=0.796x0.168 aspect=4.738 slot=0.216x0.662 yaw=-0.494 room=3.366
# feasible by reference: reference: a way with grasp end+, 47 yaw step(s) of 2.5 deg (grid 0.020 m, 16049182 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.114 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.048 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 28.304 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 47 yaw step(s) of 2.5 deg (grid 0.020 m, 16049182 nodes expanded)
name: turned-slot_test3_004
bounds: [-1.833, -2.495, 1.833, 1.833]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-1.173, -0.473]
object: {name: bar, shape: {box: [0.796, 0.168, 0.100]}, start: [0.640, 0.596, -0.494], mass: 0.3}
goal: {center: [-0.470, -1.847], size: [0.216, 0.100]}
obstacles:
  - {shape: {box: [3.566, 0.100, 0.300]}, pose: [-0.000, 1.733]}
  - {shape: {box: [0.100, 3.366, 0.300]}, pose: [1.733, -0.000]}
  - {shape: {box: [0.100, 3.366, 0.300]}, pose: [-1.733, -0.000]}
  - {shape: {box: [2.145, 0.762, 0.300]}, pose: [0.711, -2.064]}
  - {shape: {box: [1.205, 0.762, 0.300]}, pose: [-1.181, -2.064]}
  - {shape: {box: [0.216, 0.100, 0.300]}, pose: [-0.470, -2.395]}
