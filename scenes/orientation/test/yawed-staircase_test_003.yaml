# yawed-staircase_test_003: orientation test problem of `regrasp scenes --family yawed-staircase --set test` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 190 yaw step(s) of 2.5 deg (grid 0.020 m, 339761 nodes expanded)
# needs a turn: the goal yaw 2.632 rad is 2.371 rad from the start yaw -1.280 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 1000003: agent_radius=0.110 corridor=1.36 cell=0.299 shape=stick aspect=2 object=0.179x0.090 corners=8 run=1 yaw=-1.280 goal_yaw=2.632 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #######################
#   ####################..#
#   #################.....#
#   #################..####
#   #################.#####
#   ################..#####
#   #############.....#####
#   #############..########
#   #############.#########
#   ############..#########
#   #########.....#########
#   #########..############
#   #########.#############
#   ########..#############
#   #####.....#############
#   #####..################
#   #####.#################
#   ####..#################
#   #.....#################
#   #..####################
#   #######################
name: yawed-staircase_test_003
bounds: [-3.438, -3.139, 3.438, 3.139]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-2.990, -2.691]
object:
  shape: {box: [0.179, 0.090, 0.200]}
  start: [-2.691, -2.392, -1.280]
goal: {center: [2.990, 2.392], size: [0.179, 0.179], yaw: 2.632, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.877, 0.299, 0.4]}, pose: [0.000, -2.990]}
  - {shape: {box: [0.299, 0.598, 0.4]}, pose: [-3.289, -2.542]}
  - {shape: {box: [5.980, 0.299, 0.4]}, pose: [0.449, -2.691]}
  - {shape: {box: [5.083, 0.897, 0.4]}, pose: [0.897, -2.093]}
  - {shape: {box: [1.196, 0.299, 0.4]}, pose: [-2.841, -2.093]}
  - {shape: {box: [1.495, 0.897, 0.4]}, pose: [-2.691, -1.495]}
  - {shape: {box: [4.784, 0.299, 0.4]}, pose: [1.046, -1.495]}
  - {shape: {box: [3.887, 0.897, 0.4]}, pose: [1.495, -0.897]}
  - {shape: {box: [2.392, 0.299, 0.4]}, pose: [-2.242, -0.897]}
  - {shape: {box: [2.691, 0.897, 0.4]}, pose: [-2.093, -0.299]}
  - {shape: {box: [3.588, 0.299, 0.4]}, pose: [1.645, -0.299]}
  - {shape: {box: [2.691, 0.897, 0.4]}, pose: [2.093, 0.299]}
  - {shape: {box: [3.588, 0.299, 0.4]}, pose: [-1.644, 0.299]}
  - {shape: {box: [3.887, 0.897, 0.4]}, pose: [-1.495, 0.897]}
  - {shape: {box: [2.392, 0.299, 0.4]}, pose: [2.243, 0.897]}
  - {shape: {box: [1.495, 0.897, 0.4]}, pose: [2.691, 1.495]}
  - {shape: {box: [4.784, 0.299, 0.4]}, pose: [-1.046, 1.495]}
  - {shape: {box: [5.083, 0.897, 0.4]}, pose: [-0.897, 2.093]}
  - {shape: {box: [1.196, 0.299, 0.4]}, pose: [2.841, 2.093]}
  - {shape: {box: [0.299, 0.598, 0.4]}, pose: [3.289, 2.542]}
  - {shape: {box: [5.980, 0.299, 0.4]}, pose: [-0.449, 2.691]}
  - {shape: {box: [6.877, 0.299, 0.4]}, pose: [0.000, 2.990]}
