# yawed-staircase_test_010: orientation test problem of `regrasp scenes --family yawed-staircase --set test` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 177 yaw step(s) of 2.5 deg (grid 0.020 m, 236711 nodes expanded)
# needs a turn: the goal yaw 0.719 rad is 0.468 rad from the start yaw 1.187 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 1000013: agent_radius=0.110 corridor=1.38 cell=0.304 shape=box object=0.158x0.158 corners=7 run=1 yaw=1.187 goal_yaw=0.719 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ####################
#   #################..#
#   #################..#
#   #################.##
#   ################..##
#   #############.....##
#   #############..#####
#   #############.######
#   ############..######
#   #########.....######
#   #########..#########
#   #########.##########
#   ########..##########
#   #####.....##########
#   #####..#############
#   #####.##############
#   ####..##############
#   #.....##############
#   #..#################
#   ####################
name: yawed-staircase_test_010
bounds: [-3.040, -3.040, 3.040, 3.040]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-2.584, -2.280]
object:
  shape: {box: [0.158, 0.158, 0.200]}
  start: [-2.280, -2.280, 1.187]
goal: {center: [2.280, 2.584], size: [0.182, 0.182], yaw: 0.719, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.080, 0.304, 0.4]}, pose: [0.000, -2.888]}
  - {shape: {box: [0.304, 0.608, 0.4]}, pose: [-2.888, -2.432]}
  - {shape: {box: [5.168, 0.304, 0.4]}, pose: [0.456, -2.584]}
  - {shape: {box: [4.256, 0.912, 0.4]}, pose: [0.912, -1.976]}
  - {shape: {box: [1.216, 0.304, 0.4]}, pose: [-2.432, -1.976]}
  - {shape: {box: [1.520, 0.912, 0.4]}, pose: [-2.280, -1.368]}
  - {shape: {box: [3.952, 0.304, 0.4]}, pose: [1.064, -1.368]}
  - {shape: {box: [3.040, 0.912, 0.4]}, pose: [1.520, -0.760]}
  - {shape: {box: [2.432, 0.304, 0.4]}, pose: [-1.824, -0.760]}
  - {shape: {box: [2.736, 0.912, 0.4]}, pose: [-1.672, -0.152]}
  - {shape: {box: [2.736, 0.304, 0.4]}, pose: [1.672, -0.152]}
  - {shape: {box: [1.824, 0.912, 0.4]}, pose: [2.128, 0.456]}
  - {shape: {box: [3.648, 0.304, 0.4]}, pose: [-1.216, 0.456]}
  - {shape: {box: [3.952, 0.912, 0.4]}, pose: [-1.064, 1.064]}
  - {shape: {box: [1.520, 0.304, 0.4]}, pose: [2.280, 1.064]}
  - {shape: {box: [0.608, 0.912, 0.4]}, pose: [2.736, 1.672]}
  - {shape: {box: [4.864, 0.304, 0.4]}, pose: [-0.608, 1.672]}
  - {shape: {box: [5.168, 0.912, 0.4]}, pose: [-0.456, 2.280]}
  - {shape: {box: [0.304, 0.608, 0.4]}, pose: [2.888, 2.432]}
  - {shape: {box: [6.080, 0.304, 0.4]}, pose: [0.000, 2.888]}
