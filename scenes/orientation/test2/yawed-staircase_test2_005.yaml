# yawed-staircase_test2_005: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 171 yaw step(s) of 2.5 deg (grid 0.020 m, 3132137 nodes expanded)
# needs a turn: the goal yaw 1.182 rad is 2.329 rad from the start yaw -1.147 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000007: agent_radius=0.240 corridor=1.49 cell=0.715 shape=ell object=0.429x0.429 corners=6 run=2 yaw=-1.147 goal_yaw=1.182 yaw_tolerance=0.200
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
name: yawed-staircase_test2_005
bounds: [-8.223, -7.150, 8.223, 7.150]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-7.150, -5.362]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.715}}
  start: [-6.435, -5.362, -1.147]
goal: {center: [7.150, 5.362], size: [0.429, 0.429], yaw: 1.182, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [16.445, 0.715, 0.4]}, pose: [0.000, -6.792]}
  - {shape: {box: [0.715, 1.430, 0.4]}, pose: [-7.865, -5.720]}
  - {shape: {box: [14.300, 0.715, 0.4]}, pose: [1.072, -6.077]}
  - {shape: {box: [11.440, 2.860, 0.4]}, pose: [2.502, -4.290]}
  - {shape: {box: [3.575, 0.715, 0.4]}, pose: [-6.435, -4.647]}
  - {shape: {box: [4.290, 2.860, 0.4]}, pose: [-6.078, -2.860]}
  - {shape: {box: [10.725, 0.715, 0.4]}, pose: [2.860, -2.502]}
  - {shape: {box: [7.865, 2.860, 0.4]}, pose: [4.290, -0.715]}
  - {shape: {box: [7.150, 0.715, 0.4]}, pose: [-4.648, -1.072]}
  - {shape: {box: [7.865, 2.860, 0.4]}, pose: [-4.290, 0.715]}
  - {shape: {box: [7.150, 0.715, 0.4]}, pose: [4.647, 1.073]}
  - {shape: {box: [4.290, 2.860, 0.4]}, pose: [6.077, 2.860]}
  - {shape: {box: [10.725, 0.715, 0.4]}, pose: [-2.860, 2.503]}
  - {shape: {box: [11.440, 2.860, 0.4]}, pose: [-2.503, 4.290]}
  - {shape: {box: [3.575, 0.715, 0.4]}, pose: [6.435, 4.647]}
  - {shape: {box: [0.715, 1.430, 0.4]}, pose: [7.865, 5.720]}
  - {shape: {box: [14.300, 0.715, 0.4]}, pose: [-1.073, 6.077]}
  - {shape: {box: [16.445, 0.715, 0.4]}, pose: [0.000, 6.792]}
