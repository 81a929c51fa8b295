# yawed-staircase_test3_025: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part2 side+x +0.25, 65 yaw step(s) of 2.5 deg (grid 0.020 m, 695480 nodes expanded)
# needs a turn: the goal yaw 0.917 rad is 3.031 rad from the start yaw -2.114 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 3000034: agent_radius=0.110 corridor=1.34 cell=0.295 shape=ell object=0.195x0.195 corners=6 run=2 yaw=-2.114 goal_yaw=0.917 yaw_tolerance=0.200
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
name: yawed-staircase_test3_025
bounds: [-3.392, -2.950, 3.392, 2.950]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-2.655, -2.507]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.325}}
  start: [-2.655, -2.212, -2.114]
goal: {center: [2.950, 2.212], size: [0.177, 0.177], yaw: 0.917, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.785, 0.295, 0.4]}, pose: [0.000, -2.802]}
  - {shape: {box: [0.295, 0.590, 0.4]}, pose: [-3.245, -2.360]}
  - {shape: {box: [5.900, 0.295, 0.4]}, pose: [0.443, -2.507]}
  - {shape: {box: [4.720, 1.180, 0.4]}, pose: [1.033, -1.770]}
  - {shape: {box: [1.475, 0.295, 0.4]}, pose: [-2.655, -1.917]}
  - {shape: {box: [1.770, 1.180, 0.4]}, pose: [-2.507, -1.180]}
  - {shape: {box: [4.425, 0.295, 0.4]}, pose: [1.180, -1.032]}
  - {shape: {box: [3.245, 1.180, 0.4]}, pose: [1.770, -0.295]}
  - {shape: {box: [2.950, 0.295, 0.4]}, pose: [-1.917, -0.442]}
  - {shape: {box: [3.245, 1.180, 0.4]}, pose: [-1.770, 0.295]}
  - {shape: {box: [2.950, 0.295, 0.4]}, pose: [1.917, 0.442]}
  - {shape: {box: [1.770, 1.180, 0.4]}, pose: [2.507, 1.180]}
  - {shape: {box: [4.425, 0.295, 0.4]}, pose: [-1.180, 1.033]}
  - {shape: {box: [4.720, 1.180, 0.4]}, pose: [-1.032, 1.770]}
  - {shape: {box: [1.475, 0.295, 0.4]}, pose: [2.655, 1.917]}
  - {shape: {box: [0.295, 0.590, 0.4]}, pose: [3.245, 2.360]}
  - {shape: {box: [5.900, 0.295, 0.4]}, pose: [-0.442, 2.507]}
  - {shape: {box: [6.785, 0.295, 0.4]}, pose: [0.000, 2.802]}
