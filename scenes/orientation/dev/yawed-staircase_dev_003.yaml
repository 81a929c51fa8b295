# yawed-staircase_dev_003: orientation dev problem of `regrasp scenes --family yawed-staircase --set dev` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.00, 113 yaw step(s) of 2.5 deg (grid 0.020 m, 669867 nodes expanded)
# needs a turn: the goal yaw 0.350 rad is 1.788 rad from the start yaw 2.138 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 3: agent_radius=0.170 corridor=1.35 cell=0.459 shape=box object=0.184x0.184 corners=6 run=2 yaw=2.138 goal_yaw=0.350 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #######################
#   ####################..#
#   ################......#
#   ################..#####
#   ################.######
#   ################.######
#   ###############..######
#   ###########......######
#   ###########..##########
#   ###########.###########
#   ###########.###########
#   ##########..###########
#   ######......###########
#   ######..###############
#   ######.################
#   ######.################
#   #####..################
#   #......################
#   #..####################
#   #######################
name: yawed-staircase_dev_003
bounds: [-5.279, -4.590, 5.279, 4.590]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-4.590, -3.442]
object:
  shape: {box: [0.184, 0.184, 0.200]}
  start: [-4.131, -3.442, 2.138]
goal: {center: [4.590, 3.443], size: [0.275, 0.275], yaw: 0.350, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [10.557, 0.459, 0.4]}, pose: [0.000, -4.361]}
  - {shape: {box: [0.459, 0.918, 0.4]}, pose: [-5.049, -3.672]}
  - {shape: {box: [9.180, 0.459, 0.4]}, pose: [0.689, -3.901]}
  - {shape: {box: [7.344, 1.836, 0.4]}, pose: [1.607, -2.754]}
  - {shape: {box: [2.295, 0.459, 0.4]}, pose: [-4.131, -2.983]}
  - {shape: {box: [2.754, 1.836, 0.4]}, pose: [-3.902, -1.836]}
  - {shape: {box: [6.885, 0.459, 0.4]}, pose: [1.836, -1.606]}
  - {shape: {box: [5.049, 1.836, 0.4]}, pose: [2.754, -0.459]}
  - {shape: {box: [4.590, 0.459, 0.4]}, pose: [-2.984, -0.688]}
  - {shape: {box: [5.049, 1.836, 0.4]}, pose: [-2.754, 0.459]}
  - {shape: {box: [4.590, 0.459, 0.4]}, pose: [2.984, 0.689]}
  - {shape: {box: [2.754, 1.836, 0.4]}, pose: [3.901, 1.836]}
  - {shape: {box: [6.885, 0.459, 0.4]}, pose: [-1.836, 1.607]}
  - {shape: {box: [7.344, 1.836, 0.4]}, pose: [-1.607, 2.754]}
  - {shape: {box: [2.295, 0.459, 0.4]}, pose: [4.131, 2.984]}
  - {shape: {box: [0.459, 0.918, 0.4]}, pose: [5.049, 3.672]}
  - {shape: {box: [9.180, 0.459, 0.4]}, pose: [-0.689, 3.902]}
  - {shape: {box: [10.557, 0.459, 0.4]}, pose: [0.000, 4.361]}
