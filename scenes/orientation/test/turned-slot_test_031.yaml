# turned-slot_test_031: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000034: agent_radius=0.140 bar=0.660x0.073 aspect=9.041 slot=0.111x0.547 yaw=0.817 room=2.570
# feasible by reference: reference: a way with grasp end+, 17 yaw step(s) of 2.5 deg (grid 0.020 m, 9440700 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.067 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 46.811 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 17 yaw step(s) of 2.5 deg (grid 0.020 m, 9440700 nodes expanded)
name: turned-slot_test_031
bounds: [-1.435, -1.982, 1.435, 1.435]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-0.819, -0.685]
object: {name: bar, shape: {box: [0.660, 0.073, 0.100]}, start: [-0.342, 0.125, 0.817], mass: 0.3}
goal: {center: [-0.428, -1.402], size: [0.111, 0.100]}
obstacles:
  - {shape: {box: [2.770, 0.100, 0.300]}, pose: [-0.000, 1.335]}
  - {shape: {box: [0.100, 2.570, 0.300]}, pose: [1.335, -0.000]}
  - {shape: {box: [0.100, 2.570, 0.300]}, pose: [-1.335, -0.000]}
  - {shape: {box: [1.758, 0.647, 0.300]}, pose: [0.506, -1.608]}
  - {shape: {box: [0.902, 0.647, 0.300]}, pose: [-0.934, -1.608]}
  - {shape: {box: [0.111, 0.100, 0.300]}, pose: [-0.428, -1.882]}
