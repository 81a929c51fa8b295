# yawed-staircase_test2_009: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 315deg, 128 yaw step(s) of 2.5 deg (grid 0.020 m, 845741 nodes expanded)
# needs a turn: the goal yaw 1.614 rad is 2.474 rad from the start yaw -0.860 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000013: agent_radius=0.130 corridor=1.37 cell=0.356 shape=cylinder object=0.185x0.185 corners=4 run=2 yaw=-0.860 goal_yaw=1.614 yaw_tolerance=0.200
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
name: yawed-staircase_test2_009
bounds: [-3.204, -2.670, 3.204, 2.670]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-2.670, -2.136]
object:
  shape: {cylinder: [0.092, 0.200]}
  start: [-2.314, -1.780, -0.860]
goal: {center: [2.670, 1.780], size: [0.214, 0.214], yaw: 1.614, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.408, 0.356, 0.4]}, pose: [0.000, -2.492]}
  - {shape: {box: [0.356, 0.712, 0.4]}, pose: [-3.026, -1.958]}
  - {shape: {box: [5.340, 0.356, 0.4]}, pose: [0.534, -2.136]}
  - {shape: {box: [3.916, 1.424, 0.4]}, pose: [1.246, -1.246]}
  - {shape: {box: [1.780, 0.356, 0.4]}, pose: [-2.314, -1.424]}
  - {shape: {box: [2.136, 1.424, 0.4]}, pose: [-2.136, -0.534]}
  - {shape: {box: [3.560, 0.356, 0.4]}, pose: [1.424, -0.356]}
  - {shape: {box: [2.136, 1.424, 0.4]}, pose: [2.136, 0.534]}
  - {shape: {box: [3.560, 0.356, 0.4]}, pose: [-1.424, 0.356]}
  - {shape: {box: [3.916, 1.424, 0.4]}, pose: [-1.246, 1.246]}
  - {shape: {box: [1.780, 0.356, 0.4]}, pose: [2.314, 1.424]}
  - {shape: {box: [0.356, 0.712, 0.4]}, pose: [3.026, 1.958]}
  - {shape: {box: [5.340, 0.356, 0.4]}, pose: [-0.534, 2.136]}
  - {shape: {box: [6.408, 0.356, 0.4]}, pose: [0.000, 2.492]}
