# yawed-staircase_test2_026: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 64 yaw step(s) of 2.5 deg (grid 0.020 m, 2313438 nodes expanded)
# needs a turn: the goal yaw 2.337 rad is 2.976 rad from the start yaw -0.970 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000036: agent_radius=0.250 corridor=1.37 cell=0.685 shape=stick aspect=5 object=0.432x0.086 corners=7 run=2 yaw=-0.970 goal_yaw=2.337 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########################
#   #####################..#
#   #####################..#
#   #####################.##
#   #####################.##
#   ####################..##
#   ################......##
#   ################..######
#   ################.#######
#   ################.#######
#   ###############..#######
#   ###########......#######
#   ###########..###########
#   ###########.############
#   ###########.############
#   ##########..############
#   ######......############
#   ######..################
#   ######.#################
#   ######.#################
#   #####..#################
#   #......#################
#   #..#####################
#   ########################
name: yawed-staircase_test2_026
bounds: [-8.220, -8.220, 8.220, 8.220]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-7.193, -7.193]
object:
  shape: {box: [0.432, 0.086, 0.200]}
  start: [-6.508, -6.508, -0.970]
goal: {center: [6.508, 7.193], size: [0.411, 0.411], yaw: 2.337, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [16.440, 0.685, 0.4]}, pose: [0.000, -7.878]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [-7.878, -6.850]}
  - {shape: {box: [14.385, 0.685, 0.4]}, pose: [1.027, -7.193]}
  - {shape: {box: [11.645, 2.740, 0.4]}, pose: [2.398, -5.480]}
  - {shape: {box: [3.425, 0.685, 0.4]}, pose: [-6.508, -5.823]}
  - {shape: {box: [4.110, 2.740, 0.4]}, pose: [-6.165, -4.110]}
  - {shape: {box: [10.960, 0.685, 0.4]}, pose: [2.740, -3.768]}
  - {shape: {box: [8.220, 2.740, 0.4]}, pose: [4.110, -2.055]}
  - {shape: {box: [6.850, 0.685, 0.4]}, pose: [-4.795, -2.397]}
  - {shape: {box: [7.535, 2.740, 0.4]}, pose: [-4.453, -0.685]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [4.453, -0.343]}
  - {shape: {box: [4.795, 2.740, 0.4]}, pose: [5.822, 1.370]}
  - {shape: {box: [10.275, 0.685, 0.4]}, pose: [-3.083, 1.027]}
  - {shape: {box: [10.960, 2.740, 0.4]}, pose: [-2.740, 2.740]}
  - {shape: {box: [4.110, 0.685, 0.4]}, pose: [6.165, 3.082]}
  - {shape: {box: [1.370, 2.740, 0.4]}, pose: [7.535, 4.795]}
  - {shape: {box: [13.700, 0.685, 0.4]}, pose: [-1.370, 4.453]}
  - {shape: {box: [14.385, 2.740, 0.4]}, pose: [-1.027, 6.165]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [7.877, 6.850]}
  - {shape: {box: [16.440, 0.685, 0.4]}, pose: [0.000, 7.877]}
