# yawed-serpentine_test2_003: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x -0.25, 55 yaw step(s) of 2.5 deg (grid 0.020 m, 10606762 nodes expanded)
# needs a turn: the goal yaw 2.055 rad is 2.585 rad from the start yaw -0.530 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000004: agent_radius=0.240 corridor=1.45 cell=0.696 shape=stick aspect=4 object=0.105x0.418 corners=7 run=12 yaw=-0.530 goal_yaw=2.055 yaw_tolerance=0.200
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
#   ###################
name: yawed-serpentine_test2_003
bounds: [-6.612, -6.960, 6.612, 6.960]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-4.176, -5.916]
object:
  shape: {box: [0.105, 0.418, 0.200]}
  start: [-4.176, -5.220, -0.530]
goal: {center: [-4.872, 5.916], size: [0.418, 0.418], yaw: 2.055, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [13.224, 0.696, 0.4]}, pose: [0.000, -6.612]}
  - {shape: {box: [1.392, 1.392, 0.4]}, pose: [-5.916, -5.568]}
  - {shape: {box: [10.440, 0.696, 0.4]}, pose: [1.392, -5.916]}
  - {shape: {box: [0.696, 3.480, 0.4]}, pose: [6.264, -3.828]}
  - {shape: {box: [11.136, 0.696, 0.4]}, pose: [-1.044, -4.524]}
  - {shape: {box: [11.832, 0.696, 0.4]}, pose: [-0.696, -3.828]}
  - {shape: {box: [11.136, 0.696, 0.4]}, pose: [-1.044, -3.132]}
  - {shape: {box: [1.392, 3.480, 0.4]}, pose: [-5.916, -1.044]}
  - {shape: {box: [10.440, 0.696, 0.4]}, pose: [1.392, -1.740]}
  - {shape: {box: [11.136, 0.696, 0.4]}, pose: [1.044, -1.044]}
  - {shape: {box: [10.440, 0.696, 0.4]}, pose: [1.392, -0.348]}
  - {shape: {box: [0.696, 3.480, 0.4]}, pose: [6.264, 1.740]}
  - {shape: {box: [11.136, 0.696, 0.4]}, pose: [-1.044, 1.044]}
  - {shape: {box: [11.832, 0.696, 0.4]}, pose: [-0.696, 1.740]}
  - {shape: {box: [11.136, 0.696, 0.4]}, pose: [-1.044, 2.436]}
  - {shape: {box: [1.392, 2.088, 0.4]}, pose: [-5.916, 3.828]}
  - {shape: {box: [10.440, 0.696, 0.4]}, pose: [1.392, 3.828]}
  - {shape: {box: [11.136, 2.088, 0.4]}, pose: [1.044, 5.220]}
  - {shape: {box: [0.696, 1.392, 0.4]}, pose: [-6.264, 5.568]}
  - {shape: {box: [13.224, 0.696, 0.4]}, pose: [0.000, 6.612]}
