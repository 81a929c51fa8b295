# yawed-staircase_test3_007: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x -0.25, 82 yaw step(s) of 2.5 deg (grid 0.020 m, 1744178 nodes expanded)
# needs a turn: no
# yawed-staircase seed 3000010: agent_radius=0.190 corridor=1.27 cell=0.483 shape=stick aspect=3 object=0.270x0.090 corners=5 run=3 yaw=0.993 goal_yaw=0.834 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ######################
#   ###################..#
#   ###################..#
#   ###################.##
#   ###################.##
#   ###################.##
#   ##################..##
#   #############.......##
#   #############..#######
#   #############.########
#   #############.########
#   #############.########
#   ############..########
#   #######.......########
#   #######..#############
#   #######.##############
#   #######.##############
#   #######.##############
#   ######..##############
#   #.......##############
#   #..###################
#   ######################
name: yawed-staircase_test3_007
bounds: [-5.313, -5.313, 5.313, 5.313]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-4.588, -4.588]
object:
  shape: {box: [0.270, 0.090, 0.200]}
  start: [-4.105, -4.105, 0.993]
goal: {center: [4.106, 4.589], size: [0.290, 0.290], yaw: 0.834, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [10.626, 0.483, 0.4]}, pose: [0.000, -5.071]}
  - {shape: {box: [0.483, 0.966, 0.4]}, pose: [-5.071, -4.347]}
  - {shape: {box: [9.177, 0.483, 0.4]}, pose: [0.724, -4.588]}
  - {shape: {box: [6.762, 2.415, 0.4]}, pose: [1.932, -3.139]}
  - {shape: {box: [2.898, 0.483, 0.4]}, pose: [-3.864, -3.622]}
  - {shape: {box: [3.381, 2.415, 0.4]}, pose: [-3.622, -2.173]}
  - {shape: {box: [6.279, 0.483, 0.4]}, pose: [2.173, -1.690]}
  - {shape: {box: [3.864, 2.415, 0.4]}, pose: [3.381, -0.242]}
  - {shape: {box: [5.796, 0.483, 0.4]}, pose: [-2.415, -0.724]}
  - {shape: {box: [6.279, 2.415, 0.4]}, pose: [-2.173, 0.724]}
  - {shape: {box: [3.381, 0.483, 0.4]}, pose: [3.622, 1.208]}
  - {shape: {box: [0.966, 2.415, 0.4]}, pose: [4.830, 2.657]}
  - {shape: {box: [8.694, 0.483, 0.4]}, pose: [-0.966, 2.173]}
  - {shape: {box: [9.177, 2.415, 0.4]}, pose: [-0.724, 3.622]}
  - {shape: {box: [0.483, 0.966, 0.4]}, pose: [5.071, 4.347]}
  - {shape: {box: [10.626, 0.483, 0.4]}, pose: [0.000, 5.071]}
