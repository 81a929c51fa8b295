# yawed-staircase_test2_008: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 153 yaw step(s) of 2.5 deg (grid 0.020 m, 220470 nodes expanded)
# needs a turn: the goal yaw 0.374 rad is 1.505 rad from the start yaw -1.131 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000012: agent_radius=0.130 corridor=1.16 cell=0.302 shape=ell object=0.145x0.145 corners=7 run=2 yaw=-1.131 goal_yaw=0.374 yaw_tolerance=0.200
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
name: yawed-staircase_test2_008
bounds: [-3.624, -3.624, 3.624, 3.624]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-2.869, -3.171]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.241667}}
  start: [-2.869, -2.869, -1.131]
goal: {center: [2.869, 3.171], size: [0.181, 0.181], yaw: 0.374, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.248, 0.302, 0.4]}, pose: [0.000, -3.473]}
  - {shape: {box: [0.302, 0.604, 0.4]}, pose: [-3.473, -3.020]}
  - {shape: {box: [6.342, 0.302, 0.4]}, pose: [0.453, -3.171]}
  - {shape: {box: [5.134, 1.208, 0.4]}, pose: [1.057, -2.416]}
  - {shape: {box: [1.510, 0.302, 0.4]}, pose: [-2.869, -2.567]}
  - {shape: {box: [1.812, 1.208, 0.4]}, pose: [-2.718, -1.812]}
  - {shape: {box: [4.832, 0.302, 0.4]}, pose: [1.208, -1.661]}
  - {shape: {box: [3.624, 1.208, 0.4]}, pose: [1.812, -0.906]}
  - {shape: {box: [3.020, 0.302, 0.4]}, pose: [-2.114, -1.057]}
  - {shape: {box: [3.322, 1.208, 0.4]}, pose: [-1.963, -0.302]}
  - {shape: {box: [3.322, 0.302, 0.4]}, pose: [1.963, -0.151]}
  - {shape: {box: [2.114, 1.208, 0.4]}, pose: [2.567, 0.604]}
  - {shape: {box: [4.530, 0.302, 0.4]}, pose: [-1.359, 0.453]}
  - {shape: {box: [4.832, 1.208, 0.4]}, pose: [-1.208, 1.208]}
  - {shape: {box: [1.812, 0.302, 0.4]}, pose: [2.718, 1.359]}
  - {shape: {box: [0.604, 1.208, 0.4]}, pose: [3.322, 2.114]}
  - {shape: {box: [6.040, 0.302, 0.4]}, pose: [-0.604, 1.963]}
  - {shape: {box: [6.342, 1.208, 0.4]}, pose: [-0.453, 2.718]}
  - {shape: {box: [0.302, 0.604, 0.4]}, pose: [3.473, 3.020]}
  - {shape: {box: [7.248, 0.302, 0.4]}, pose: [0.000, 3.473]}
