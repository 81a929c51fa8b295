# yawed-staircase_test3_026: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part2 side+y +0.00, 164 yaw step(s) of 2.5 deg (grid 0.020 m, 662618 nodes expanded)
# needs a turn: the goal yaw -1.610 rad is 3.138 rad from the start yaw 1.535 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 3000035: agent_radius=0.200 corridor=1.49 cell=0.596 shape=ell object=0.411x0.411 corners=5 run=2 yaw=1.535 goal_yaw=-1.610 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###################
#   ################..#
#   ################..#
#   ################.##
#   ################.##
#   ###############..##
#   ###########......##
#   ###########..######
#   ###########.#######
#   ###########.#######
#   ##########..#######
#   ######......#######
#   ######..###########
#   ######.############
#   ######.############
#   #####..############
#   #......############
#   #..################
#   ###################
name: yawed-staircase_test3_026
bounds: [-5.662, -5.662, 5.662, 5.662]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-4.172, -4.768]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.685}}
  start: [-4.172, -4.172, 1.535]
goal: {center: [4.172, 4.768], size: [0.358, 0.358], yaw: -1.610, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [11.324, 0.596, 0.4]}, pose: [0.000, -5.364]}
  - {shape: {box: [0.596, 1.192, 0.4]}, pose: [-5.364, -4.470]}
  - {shape: {box: [9.536, 0.596, 0.4]}, pose: [0.894, -4.768]}
  - {shape: {box: [7.152, 2.384, 0.4]}, pose: [2.086, -3.278]}
  - {shape: {box: [2.980, 0.596, 0.4]}, pose: [-4.172, -3.576]}
  - {shape: {box: [3.576, 2.384, 0.4]}, pose: [-3.874, -2.086]}
  - {shape: {box: [6.556, 0.596, 0.4]}, pose: [2.384, -1.788]}
  - {shape: {box: [4.172, 2.384, 0.4]}, pose: [3.576, -0.298]}
  - {shape: {box: [5.960, 0.596, 0.4]}, pose: [-2.682, -0.596]}
  - {shape: {box: [6.556, 2.384, 0.4]}, pose: [-2.384, 0.894]}
  - {shape: {box: [3.576, 0.596, 0.4]}, pose: [3.874, 1.192]}
  - {shape: {box: [1.192, 2.384, 0.4]}, pose: [5.066, 2.682]}
  - {shape: {box: [8.940, 0.596, 0.4]}, pose: [-1.192, 2.384]}
  - {shape: {box: [9.536, 2.384, 0.4]}, pose: [-0.894, 3.874]}
  - {shape: {box: [0.596, 1.192, 0.4]}, pose: [5.364, 4.470]}
  - {shape: {box: [11.324, 0.596, 0.4]}, pose: [0.000, 5.364]}
