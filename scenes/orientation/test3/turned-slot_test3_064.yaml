# turned-slot_test3_064: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000068: agent_radius=0.180 bar=0.844x0.129 aspect=6.543 slot=0.173x0.667 yaw=0.260 room=3.344
# feasible by reference: reference: a way with grasp end+, 42 yaw step(s) of 2.5 deg (grid 0.020 m, 15253722 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.095 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 14.897 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 42 yaw step(s) of 2.5 deg (grid 0.020 m, 15253722 nodes expanded)
name: turned-slot_test3_064
bounds: [-1.822, -1.822, 1.822, 2.489]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [0.140, -0.582]
object: {name: bar, shape: {box: [0.844, 0.129, 0.100]}, start: [-1.085, 1.027, 0.260], mass: 0.3}
goal: {center: [-0.752, 1.817], size: [0.173, 0.100]}
obstacles:
  - {shape: {box: [3.544, 0.100, 0.300]}, pose: [0.000, -1.722]}
  - {shape: {box: [0.100, 3.344, 0.300]}, pose: [-1.722, 0.000]}
  - {shape: {box: [0.100, 3.344, 0.300]}, pose: [1.722, 0.000]}
  - {shape: {box: [0.934, 0.767, 0.300]}, pose: [-1.305, 2.056]}
  - {shape: {box: [2.438, 0.767, 0.300]}, pose: [0.553, 2.056]}
  - {shape: {box: [0.173, 0.100, 0.300]}, pose: [-0.752, 2.389]}
