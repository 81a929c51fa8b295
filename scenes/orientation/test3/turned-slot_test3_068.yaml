# turned-slot_test3_068: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000072: agent_radius=0.180 bar=0.717x0.096 aspect=7.469 slot=0.136x0.587 yaw=0.529 room=2.718
# feasible by reference: reference: a way with grasp end-, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 9842551 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.078 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 30.309 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 9842551 nodes expanded)
name: turned-slot_test3_068
bounds: [-1.509, -1.509, 1.509, 2.096]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-0.575, -0.535]
object: {name: bar, shape: {box: [0.717, 0.096, 0.100]}, start: [0.782, -0.031, 0.529], mass: 0.3}
goal: {center: [0.144, 1.487], size: [0.136, 0.100]}
obstacles:
  - {shape: {box: [2.918, 0.100, 0.300]}, pose: [0.000, -1.409]}
  - {shape: {box: [0.100, 2.718, 0.300]}, pose: [-1.409, 0.000]}
  - {shape: {box: [0.100, 2.718, 0.300]}, pose: [1.409, 0.000]}
  - {shape: {box: [1.535, 0.687, 0.300]}, pose: [-0.692, 1.703]}
  - {shape: {box: [1.247, 0.687, 0.300]}, pose: [0.836, 1.703]}
  - {shape: {box: [0.136, 0.100, 0.300]}, pose: [0.144, 1.996]}
