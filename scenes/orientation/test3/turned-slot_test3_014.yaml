# turned-slot_test3_014: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000014: agent_radius=0.220 bar=0.937x0.159 aspect=5.893 slot=0.215x0.729 yaw=-0.018 room=3.508
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 16109808 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.110 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.056 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 1.031 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 16109808 nodes expanded)
name: turned-slot_test3_014
bounds: [-1.904, -1.904, 1.904, 2.633]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [1.397, -1.465]
object: {name: bar, shape: {box: [0.937, 0.159, 0.100]}, start: [-0.616, 0.820, -0.018], mass: 0.3}
goal: {center: [-0.534, 1.914], size: [0.215, 0.100]}
obstacles:
  - {shape: {box: [3.708, 0.100, 0.300]}, pose: [0.000, -1.804]}
  - {shape: {box: [0.100, 3.508, 0.300]}, pose: [-1.804, 0.000]}
  - {shape: {box: [0.100, 3.508, 0.300]}, pose: [1.804, 0.000]}
  - {shape: {box: [1.213, 0.829, 0.300]}, pose: [-1.248, 2.169]}
  - {shape: {box: [2.281, 0.829, 0.300]}, pose: [0.714, 2.169]}
  - {shape: {box: [0.215, 0.100, 0.300]}, pose: [-0.534, 2.533]}
