# yawed-staircase_test_011: orientation test problem of `regrasp scenes --family yawed-staircase --set test` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part2 side-x +0.00, 76 yaw step(s) of 2.5 deg (grid 0.020 m, 693202 nodes expanded)
# needs a turn: the goal yaw 1.799 rad is 0.262 rad from the start yaw 1.537 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 1000014: agent_radius=0.100 corridor=1.42 cell=0.284 shape=ell object=0.125x0.125 corners=9 run=1 yaw=1.537 goal_yaw=1.799 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########################
#   #####################..#
#   #####################..#
#   #####################.##
#   ####################..##
#   #################.....##
#   #################..#####
#   #################.######
#   ################..######
#   #############.....######
#   #############..#########
#   #############.##########
#   ############..##########
#   #########.....##########
#   #########..#############
#   #########.##############
#   ########..##############
#   #####.....##############
#   #####..#################
#   #####.##################
#   ####..##################
#   #.....##################
#   #..#####################
#   ########################
name: yawed-staircase_test_011
bounds: [-3.408, -3.408, 3.408, 3.408]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-2.982, -2.982]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.208333}}
  start: [-2.698, -2.698, 1.537]
goal: {center: [2.698, 2.982], size: [0.170, 0.170], yaw: 1.799, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.816, 0.284, 0.4]}, pose: [0.000, -3.266]}
  - {shape: {box: [0.284, 0.568, 0.4]}, pose: [-3.266, -2.840]}
  - {shape: {box: [5.964, 0.284, 0.4]}, pose: [0.426, -2.982]}
  - {shape: {box: [5.112, 0.852, 0.4]}, pose: [0.852, -2.414]}
  - {shape: {box: [1.136, 0.284, 0.4]}, pose: [-2.840, -2.414]}
  - {shape: {box: [1.420, 0.852, 0.4]}, pose: [-2.698, -1.846]}
  - {shape: {box: [4.828, 0.284, 0.4]}, pose: [0.994, -1.846]}
  - {shape: {box: [3.976, 0.852, 0.4]}, pose: [1.420, -1.278]}
  - {shape: {box: [2.272, 0.284, 0.4]}, pose: [-2.272, -1.278]}
  - {shape: {box: [2.556, 0.852, 0.4]}, pose: [-2.130, -0.710]}
  - {shape: {box: [3.692, 0.284, 0.4]}, pose: [1.562, -0.710]}
  - {shape: {box: [2.840, 0.852, 0.4]}, pose: [1.988, -0.142]}
  - {shape: {box: [3.408, 0.284, 0.4]}, pose: [-1.704, -0.142]}
  - {shape: {box: [3.692, 0.852, 0.4]}, pose: [-1.562, 0.426]}
  - {shape: {box: [2.556, 0.284, 0.4]}, pose: [2.130, 0.426]}
  - {shape: {box: [1.704, 0.852, 0.4]}, pose: [2.556, 0.994]}
  - {shape: {box: [4.544, 0.284, 0.4]}, pose: [-1.136, 0.994]}
  - {shape: {box: [4.828, 0.852, 0.4]}, pose: [-0.994, 1.562]}
  - {shape: {box: [1.420, 0.284, 0.4]}, pose: [2.698, 1.562]}
  - {shape: {box: [0.568, 0.852, 0.4]}, pose: [3.124, 2.130]}
  - {shape: {box: [5.680, 0.284, 0.4]}, pose: [-0.568, 2.130]}
  - {shape: {box: [5.964, 0.852, 0.4]}, pose: [-0.426, 2.698]}
  - {shape: {box: [0.284, 0.568, 0.4]}, pose: [3.266, 2.840]}
  - {shape: {box: [6.816, 0.284, 0.4]}, pose: [0.000, 3.266]}
