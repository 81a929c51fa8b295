# yawed-slot_test2_014: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.25, 99 yaw step(s) of 2.5 deg (grid 0.020 m, 3413351 nodes expanded)
# needs a turn: the goal yaw 1.520 rad is 2.241 rad from the start yaw -2.522 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000028: agent_radius=0.210 shape=stick aspect=2 object=0.611x0.306 walls=4 clearance=0.048 gap=0.516 slot=0.366 wall_thickness=0.311 yaw=-2.522 goal_yaw=1.520 yaw_tolerance=0.200
name: yawed-slot_test2_014
bounds: [-5.462, -1.325, 5.462, 1.325]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-4.309, -0.513]
object:
  shape: {box: [0.611, 0.306, 0.200]}
  start: [-4.650, 0.232, -2.522]
goal: {center: [3.894, 0.188], size: [0.300, 0.300], yaw: 1.520, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.311, 1.015, 0.4]}, pose: [-3.366, -0.818]}
  - {shape: {box: [0.311, 0.579, 0.4]}, pose: [-3.366, 0.345]}
  - {shape: {box: [0.311, 0.560, 0.4]}, pose: [-1.125, -1.045]}
  - {shape: {box: [0.311, 1.034, 0.4]}, pose: [-1.125, 0.118]}
  - {shape: {box: [0.311, 0.655, 0.4]}, pose: [1.255, -0.998]}
  - {shape: {box: [0.311, 0.939, 0.4]}, pose: [1.255, 0.165]}
  - {shape: {box: [0.311, 0.521, 0.4]}, pose: [3.336, -1.065]}
  - {shape: {box: [0.311, 1.073, 0.4]}, pose: [3.336, 0.099]}
  - {shape: {box: [0.922, 0.100, 0.4]}, pose: [-5.001, 0.585]}
  - {shape: {box: [0.502, 0.100, 0.4]}, pose: [-3.773, 0.585]}
  - {shape: {box: [0.404, 0.100, 0.4]}, pose: [-3.009, 0.585]}
  - {shape: {box: [1.010, 0.100, 0.4]}, pose: [-1.786, 0.585]}
  - {shape: {box: [0.554, 0.100, 0.4]}, pose: [-0.693, 0.585]}
  - {shape: {box: [1.000, 0.100, 0.4]}, pose: [0.600, 0.585]}
  - {shape: {box: [1.117, 0.100, 0.4]}, pose: [1.970, 0.585]}
  - {shape: {box: [0.137, 0.100, 0.4]}, pose: [3.113, 0.585]}
  - {shape: {box: [0.252, 0.100, 0.4]}, pose: [3.618, 0.585]}
  - {shape: {box: [1.202, 0.100, 0.4]}, pose: [4.861, 0.585]}
