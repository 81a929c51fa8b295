# yawed-staircase_test3_021: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 9 yaw step(s) of 2.5 deg (grid 0.020 m, 955107 nodes expanded)
# needs a turn: the goal yaw 0.727 rad is 0.588 rad from the start yaw 1.315 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 3000030: agent_radius=0.210 corridor=1.38 cell=0.580 shape=stick aspect=5 object=0.073x0.365 corners=4 run=2 yaw=1.315 goal_yaw=0.727 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##################
#   ###############..#
#   ###########......#
#   ###########..#####
#   ###########.######
#   ###########.######
#   ##########..######
#   ######......######
#   ######..##########
#   ######.###########
#   ######.###########
#   #####..###########
#   #......###########
#   #..###############
#   ##################
name: yawed-staircase_test3_021
bounds: [-5.220, -4.350, 5.220, 4.350]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-3.770, -3.480]
object:
  shape: {box: [0.073, 0.365, 0.200]}
  start: [-3.770, -2.900, 1.315]
goal: {center: [4.350, 2.900], size: [0.348, 0.348], yaw: 0.727, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [10.440, 0.580, 0.4]}, pose: [0.000, -4.060]}
  - {shape: {box: [0.580, 1.160, 0.4]}, pose: [-4.930, -3.190]}
  - {shape: {box: [8.700, 0.580, 0.4]}, pose: [0.870, -3.480]}
  - {shape: {box: [6.380, 2.320, 0.4]}, pose: [2.030, -2.030]}
  - {shape: {box: [2.900, 0.580, 0.4]}, pose: [-3.770, -2.320]}
  - {shape: {box: [3.480, 2.320, 0.4]}, pose: [-3.480, -0.870]}
  - {shape: {box: [5.800, 0.580, 0.4]}, pose: [2.320, -0.580]}
  - {shape: {box: [3.480, 2.320, 0.4]}, pose: [3.480, 0.870]}
  - {shape: {box: [5.800, 0.580, 0.4]}, pose: [-2.320, 0.580]}
  - {shape: {box: [6.380, 2.320, 0.4]}, pose: [-2.030, 2.030]}
  - {shape: {box: [2.900, 0.580, 0.4]}, pose: [3.770, 2.320]}
  - {shape: {box: [0.580, 1.160, 0.4]}, pose: [4.930, 3.190]}
  - {shape: {box: [8.700, 0.580, 0.4]}, pose: [-0.870, 3.480]}
  - {shape: {box: [10.440, 0.580, 0.4]}, pose: [0.000, 4.060]}
