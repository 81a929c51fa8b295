# turned-slot_test3_042: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000045: agent_radius=0.140 bar=0.728x0.119 aspect=6.118 slot=0.169x0.604 yaw=-0.310 room=3.014
# feasible by reference: reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 13330458 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.090 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 17.762 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 29 yaw step(s) of 2.5 deg (grid 0.020 m, 13330458 nodes expanded)
name: turned-slot_test3_042
bounds: [-1.657, -1.657, 1.657, 2.261]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-0.455, 0.712]
object: {name: bar, shape: {box: [0.728, 0.119, 0.100]}, start: [0.057, -0.843, -0.310], mass: 0.3}
goal: {center: [0.631, 1.647], size: [0.169, 0.100]}
obstacles:
  - {shape: {box: [3.214, 0.100, 0.300]}, pose: [0.000, -1.557]}
  - {shape: {box: [0.100, 3.014, 0.300]}, pose: [-1.557, 0.000]}
  - {shape: {box: [0.100, 3.014, 0.300]}, pose: [1.557, 0.000]}
  - {shape: {box: [2.154, 0.704, 0.300]}, pose: [-0.530, 1.859]}
  - {shape: {box: [0.892, 0.704, 0.300]}, pose: [1.161, 1.859]}
  - {shape: {box: [0.169, 0.100, 0.300]}, pose: [0.631, 2.161]}
