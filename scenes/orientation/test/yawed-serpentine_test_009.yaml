# yawed-serpentine_test_009: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 180deg, 63 yaw step(s) of 2.5 deg (grid 0.020 m, 8133280 nodes expanded)
# needs a turn: the goal yaw -2.573 rad is 2.468 rad from the start yaw 1.242 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000010: agent_radius=0.240 corridor=1.46 cell=0.701 shape=cylinder object=0.301x0.301 corners=11 run=10 yaw=1.242 goal_yaw=-2.573 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #################
#   #..##############
#   #..##############
#   ##.##############
#   ##..#############
#   ##..............#
#   ##############..#
#   ###############.#
#   ##############..#
#   ##..............#
#   ##..#############
#   ##.##############
#   ##..#############
#   ##..............#
#   ##############..#
#   ###############.#
#   ##############..#
#   ##..............#
#   ##..#############
#   ##.##############
#   ##..#############
#   ##..............#
#   ##############..#
#   ###############.#
#   ##############..#
#   ##..............#
#   ##..#############
#   #################
name: yawed-serpentine_test_009
bounds: [-5.958, -9.814, 5.958, 9.814]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-3.505, -8.762]
object:
  shape: {cylinder: [0.150, 0.200]}
  start: [-3.505, -8.062, 1.242]
goal: {center: [-4.206, 8.762], size: [0.421, 0.421], yaw: -2.573, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [11.917, 0.701, 0.4]}, pose: [0.000, -9.463]}
  - {shape: {box: [1.402, 1.402, 0.4]}, pose: [-5.258, -8.412]}
  - {shape: {box: [9.113, 0.701, 0.4]}, pose: [1.402, -8.762]}
  - {shape: {box: [0.701, 3.505, 0.4]}, pose: [5.608, -6.660]}
  - {shape: {box: [9.814, 0.701, 0.4]}, pose: [-1.051, -7.361]}
  - {shape: {box: [10.515, 0.701, 0.4]}, pose: [-0.701, -6.660]}
  - {shape: {box: [9.814, 0.701, 0.4]}, pose: [-1.051, -5.959]}
  - {shape: {box: [1.402, 3.505, 0.4]}, pose: [-5.258, -3.856]}
  - {shape: {box: [9.113, 0.701, 0.4]}, pose: [1.402, -4.557]}
  - {shape: {box: [9.814, 0.701, 0.4]}, pose: [1.051, -3.856]}
  - {shape: {box: [9.113, 0.701, 0.4]}, pose: [1.402, -3.155]}
  - {shape: {box: [0.701, 3.505, 0.4]}, pose: [5.608, -1.052]}
  - {shape: {box: [9.814, 0.701, 0.4]}, pose: [-1.051, -1.753]}
  - {shape: {box: [10.515, 0.701, 0.4]}, pose: [-0.701, -1.052]}
  - {shape: {box: [9.814, 0.701, 0.4]}, pose: [-1.051, -0.351]}
  - {shape: {box: [1.402, 3.505, 0.4]}, pose: [-5.258, 1.752]}
  - {shape: {box: [9.113, 0.701, 0.4]}, pose: [1.402, 1.051]}
  - {shape: {box: [9.814, 0.701, 0.4]}, pose: [1.051, 1.752]}
  - {shape: {box: [9.113, 0.701, 0.4]}, pose: [1.402, 2.454]}
  - {shape: {box: [0.701, 3.505, 0.4]}, pose: [5.608, 4.556]}
  - {shape: {box: [9.814, 0.701, 0.4]}, pose: [-1.051, 3.855]}
  - {shape: {box: [10.515, 0.701, 0.4]}, pose: [-0.701, 4.556]}
  - {shape: {box: [9.814, 0.701, 0.4]}, pose: [-1.051, 5.257]}
  - {shape: {box: [1.402, 2.103, 0.4]}, pose: [-5.258, 6.659]}
  - {shape: {box: [9.113, 0.701, 0.4]}, pose: [1.402, 6.659]}
  - {shape: {box: [9.814, 2.103, 0.4]}, pose: [1.051, 8.061]}
  - {shape: {box: [0.701, 1.402, 0.4]}, pose: [-5.608, 8.412]}
  - {shape: {box: [11.917, 0.701, 0.4]}, pose: [0.000, 9.463]}
