# turned-slot_test_045: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000050: agent_radius=0.240 bar=0.900x0.102 aspect=8.824 slot=0.140x0.681 yaw=0.526 room=3.370
# feasible by reference: reference: a way with grasp end-, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 14559376 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.081 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 30.138 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 14559376 nodes expanded)
name: turned-slot_test_045
bounds: [-1.835, -2.516, 1.835, 1.835]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-1.389, -0.776]
object: {name: bar, shape: {box: [0.900, 0.102, 0.100]}, start: [1.039, -0.013, 0.526], mass: 0.3}
goal: {center: [0.476, -1.816], size: [0.140, 0.100]}
obstacles:
  - {shape: {box: [3.570, 0.100, 0.300]}, pose: [-0.000, 1.735]}
  - {shape: {box: [0.100, 3.370, 0.300]}, pose: [1.735, -0.000]}
  - {shape: {box: [0.100, 3.370, 0.300]}, pose: [-1.735, -0.000]}
  - {shape: {box: [1.239, 0.781, 0.300]}, pose: [1.166, -2.076]}
  - {shape: {box: [2.191, 0.781, 0.300]}, pose: [-0.690, -2.076]}
  - {shape: {box: [0.140, 0.100, 0.300]}, pose: [0.476, -2.416]}
