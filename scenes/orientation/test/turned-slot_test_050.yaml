# turned-slot_test_050: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000056: agent_radius=0.240 bar=0.992x0.109 aspect=9.101 slot=0.167x0.730 yaw=-0.035 room=3.192
# feasible by reference: reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 12852062 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.084 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 2.005 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 12852062 nodes expanded)
name: turned-slot_test_050
bounds: [-1.746, -2.476, 1.746, 1.746]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-0.694, -0.742]
object: {name: bar, shape: {box: [0.992, 0.109, 0.100]}, start: [-0.108, 0.531, 0.035], mass: 0.3}
goal: {center: [-0.476, -1.730], size: [0.167, 0.100]}
obstacles:
  - {shape: {box: [3.392, 0.100, 0.300]}, pose: [0.000, 1.646]}
  - {shape: {box: [0.100, 3.192, 0.300]}, pose: [-1.646, -0.000]}
  - {shape: {box: [0.100, 3.192, 0.300]}, pose: [1.646, -0.000]}
  - {shape: {box: [1.137, 0.830, 0.300]}, pose: [-1.128, -2.011]}
  - {shape: {box: [2.089, 0.830, 0.300]}, pose: [0.652, -2.011]}
  - {shape: {box: [0.167, 0.100, 0.300]}, pose: [-0.476, -2.376]}
