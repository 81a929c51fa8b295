# turned-slot_test_032: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000035: agent_radius=0.180 bar=1.171x0.145 aspect=8.076 slot=0.189x0.839 yaw=0.477 room=3.802
# feasible by reference: reference: a way with grasp end+, 47 yaw step(s) of 2.5 deg (grid 0.020 m, 19871278 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.103 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 27.330 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 47 yaw step(s) of 2.5 deg (grid 0.020 m, 19871278 nodes expanded)
name: turned-slot_test_032
bounds: [-2.051, -2.890, 2.051, 2.051]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [1.082, -0.848]
object: {name: bar, shape: {box: [1.171, 0.145, 0.100]}, start: [0.449, 1.109, -0.477], mass: 0.3}
goal: {center: [-0.278, -2.054], size: [0.189, 0.100]}
obstacles:
  - {shape: {box: [4.002, 0.100, 0.300]}, pose: [0.000, 1.951]}
  - {shape: {box: [0.100, 3.802, 0.300]}, pose: [-1.951, -0.000]}
  - {shape: {box: [0.100, 3.802, 0.300]}, pose: [1.951, -0.000]}
  - {shape: {box: [1.628, 0.939, 0.300]}, pose: [-1.187, -2.371]}
  - {shape: {box: [2.185, 0.939, 0.300]}, pose: [0.909, -2.371]}
  - {shape: {box: [0.189, 0.100, 0.300]}, pose: [-0.278, -2.790]}
