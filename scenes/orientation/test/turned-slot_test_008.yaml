# turned-slot_test_008: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000009: agent_radius=0.180 bar=0.942x0.118 aspect=7.983 slot=0.168x0.710 yaw=-0.399 room=3.138
# feasible by reference: reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 13016068 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.089 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 22.861 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 13016068 nodes expanded)
name: turned-slot_test_008
bounds: [-1.719, -1.719, 1.719, 2.429]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [0.055, -0.745]
object: {name: bar, shape: {box: [0.942, 0.118, 0.100]}, start: [0.033, 0.074, -0.399], mass: 0.3}
goal: {center: [-0.211, 1.708], size: [0.168, 0.100]}
obstacles:
  - {shape: {box: [3.338, 0.100, 0.300]}, pose: [0.000, -1.619]}
  - {shape: {box: [0.100, 3.138, 0.300]}, pose: [-1.619, 0.000]}
  - {shape: {box: [0.100, 3.138, 0.300]}, pose: [1.619, 0.000]}
  - {shape: {box: [1.374, 0.810, 0.300]}, pose: [-0.982, 1.974]}
  - {shape: {box: [1.796, 0.810, 0.300]}, pose: [0.771, 1.974]}
  - {shape: {box: [0.168, 0.100, 0.300]}, pose: [-0.211, 2.329]}
