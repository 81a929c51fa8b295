# yawed-serpentine_test3_028: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 107 yaw step(s) of 2.5 deg (grid 0.020 m, 1513918 nodes expanded)
# needs a turn: the goal yaw -0.886 rad is 0.748 rad from the start yaw -0.138 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000037: agent_radius=0.210 corridor=1.23 cell=0.517 shape=stick aspect=3 object=0.071x0.212 corners=11 run=8 yaw=-0.138 goal_yaw=-0.886 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   #..############
#   #..############
#   ##.############
#   ##..###########
#   ##............#
#   ############..#
#   #############.#
#   ############..#
#   ##............#
#   ##..###########
#   ##.############
#   ##..###########
#   ##............#
#   ############..#
#   #############.#
#   ############..#
#   ##............#
#   ##..###########
#   ##.############
#   ##..###########
#   ##............#
#   ############..#
#   #############.#
#   ############..#
#   ##............#
#   ##..###########
#   ###############
name: yawed-serpentine_test3_028
bounds: [-3.877, -7.238, 3.877, 7.238]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-2.585, -6.463]
object:
  shape: {box: [0.071, 0.212, 0.200]}
  start: [-2.068, -5.946, -0.138]
goal: {center: [-2.585, 6.462], size: [0.310, 0.310], yaw: -0.886, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.755, 0.517, 0.4]}, pose: [0.000, -6.980]}
  - {shape: {box: [1.034, 1.034, 0.4]}, pose: [-3.361, -6.204]}
  - {shape: {box: [5.687, 0.517, 0.4]}, pose: [1.034, -6.463]}
  - {shape: {box: [0.517, 2.585, 0.4]}, pose: [3.619, -4.912]}
  - {shape: {box: [6.204, 0.517, 0.4]}, pose: [-0.775, -5.429]}
  - {shape: {box: [6.721, 0.517, 0.4]}, pose: [-0.517, -4.912]}
  - {shape: {box: [6.204, 0.517, 0.4]}, pose: [-0.775, -4.395]}
  - {shape: {box: [1.034, 2.585, 0.4]}, pose: [-3.361, -2.844]}
  - {shape: {box: [5.687, 0.517, 0.4]}, pose: [1.034, -3.361]}
  - {shape: {box: [6.204, 0.517, 0.4]}, pose: [0.776, -2.844]}
  - {shape: {box: [5.687, 0.517, 0.4]}, pose: [1.034, -2.327]}
  - {shape: {box: [0.517, 2.585, 0.4]}, pose: [3.619, -0.776]}
  - {shape: {box: [6.204, 0.517, 0.4]}, pose: [-0.775, -1.293]}
  - {shape: {box: [6.721, 0.517, 0.4]}, pose: [-0.517, -0.776]}
  - {shape: {box: [6.204, 0.517, 0.4]}, pose: [-0.775, -0.259]}
  - {shape: {box: [1.034, 2.585, 0.4]}, pose: [-3.361, 1.292]}
  - {shape: {box: [5.687, 0.517, 0.4]}, pose: [1.034, 0.776]}
  - {shape: {box: [6.204, 0.517, 0.4]}, pose: [0.776, 1.292]}
  - {shape: {box: [5.687, 0.517, 0.4]}, pose: [1.034, 1.809]}
  - {shape: {box: [0.517, 2.585, 0.4]}, pose: [3.619, 3.360]}
  - {shape: {box: [6.204, 0.517, 0.4]}, pose: [-0.775, 2.843]}
  - {shape: {box: [6.721, 0.517, 0.4]}, pose: [-0.517, 3.360]}
  - {shape: {box: [6.204, 0.517, 0.4]}, pose: [-0.775, 3.878]}
  - {shape: {box: [1.034, 1.551, 0.4]}, pose: [-3.361, 4.911]}
  - {shape: {box: [5.687, 0.517, 0.4]}, pose: [1.034, 4.911]}
  - {shape: {box: [6.204, 1.551, 0.4]}, pose: [0.776, 5.946]}
  - {shape: {box: [0.517, 1.034, 0.4]}, pose: [-3.619, 6.204]}
  - {shape: {box: [7.755, 0.517, 0.4]}, pose: [0.000, 6.980]}
