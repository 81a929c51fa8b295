# yawed-serpentine_test3_022: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 4935594 nodes expanded)
# needs a turn: the goal yaw -0.876 rad is 2.660 rad from the start yaw 1.784 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000027: agent_radius=0.200 corridor=1.43 cell=0.572 shape=stick aspect=4 object=0.095x0.378 corners=11 run=12 yaw=1.784 goal_yaw=-0.876 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###################
#   #..################
#   #..################
#   ##.################
#   ##..###############
#   ##................#
#   ################..#
#   #################.#
#   ################..#
#   ##................#
#   ##..###############
#   ##.################
#   ##..###############
#   ##................#
#   ################..#
#   #################.#
#   ################..#
#   ##................#
#   ##..###############
#   ##.################
#   ##..###############
#   ##................#
#   ################..#
#   #################.#
#   ################..#
#   ##................#
#   ##..###############
#   ###################
name: yawed-serpentine_test3_022
bounds: [-5.434, -8.008, 5.434, 8.008]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-4.004, -6.578]
object:
  shape: {box: [0.095, 0.378, 0.200]}
  start: [-3.432, -6.578, 1.784]
goal: {center: [-4.004, 7.150], size: [0.343, 0.343], yaw: -0.876, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [10.868, 0.572, 0.4]}, pose: [0.000, -7.722]}
  - {shape: {box: [1.144, 1.144, 0.4]}, pose: [-4.862, -6.864]}
  - {shape: {box: [8.580, 0.572, 0.4]}, pose: [1.144, -7.150]}
  - {shape: {box: [0.572, 2.860, 0.4]}, pose: [5.148, -5.434]}
  - {shape: {box: [9.152, 0.572, 0.4]}, pose: [-0.858, -6.006]}
  - {shape: {box: [9.724, 0.572, 0.4]}, pose: [-0.572, -5.434]}
  - {shape: {box: [9.152, 0.572, 0.4]}, pose: [-0.858, -4.862]}
  - {shape: {box: [1.144, 2.860, 0.4]}, pose: [-4.862, -3.146]}
  - {shape: {box: [8.580, 0.572, 0.4]}, pose: [1.144, -3.718]}
  - {shape: {box: [9.152, 0.572, 0.4]}, pose: [0.858, -3.146]}
  - {shape: {box: [8.580, 0.572, 0.4]}, pose: [1.144, -2.574]}
  - {shape: {box: [0.572, 2.860, 0.4]}, pose: [5.148, -0.858]}
  - {shape: {box: [9.152, 0.572, 0.4]}, pose: [-0.858, -1.430]}
  - {shape: {box: [9.724, 0.572, 0.4]}, pose: [-0.572, -0.858]}
  - {shape: {box: [9.152, 0.572, 0.4]}, pose: [-0.858, -0.286]}
  - {shape: {box: [1.144, 2.860, 0.4]}, pose: [-4.862, 1.430]}
  - {shape: {box: [8.580, 0.572, 0.4]}, pose: [1.144, 0.858]}
  - {shape: {box: [9.152, 0.572, 0.4]}, pose: [0.858, 1.430]}
  - {shape: {box: [8.580, 0.572, 0.4]}, pose: [1.144, 2.002]}
  - {shape: {box: [0.572, 2.860, 0.4]}, pose: [5.148, 3.718]}
  - {shape: {box: [9.152, 0.572, 0.4]}, pose: [-0.858, 3.146]}
  - {shape: {box: [9.724, 0.572, 0.4]}, pose: [-0.572, 3.718]}
  - {shape: {box: [9.152, 0.572, 0.4]}, pose: [-0.858, 4.290]}
  - {shape: {box: [1.144, 1.716, 0.4]}, pose: [-4.862, 5.434]}
  - {shape: {box: [8.580, 0.572, 0.4]}, pose: [1.144, 5.434]}
  - {shape: {box: [9.152, 1.716, 0.4]}, pose: [0.858, 6.578]}
  - {shape: {box: [0.572, 1.144, 0.4]}, pose: [-5.148, 6.864]}
  - {shape: {box: [10.868, 0.572, 0.4]}, pose: [0.000, 7.722]}
