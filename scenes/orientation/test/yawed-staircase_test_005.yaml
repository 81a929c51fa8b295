# yawed-staircase_test_005: orientation test problem of `regrasp scenes --family yawed-staircase --set test` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 0deg, 203 yaw step(s) of 2.5 deg (grid 0.020 m, 752123 nodes expanded)
# needs a turn: the goal yaw 0.305 rad is 2.336 rad from the start yaw -2.031 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 1000006: agent_radius=0.200 corridor=1.32 cell=0.528 shape=cylinder object=0.338x0.338 corners=7 run=2 yaw=-2.031 goal_yaw=0.305 yaw_tolerance=0.200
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
name: yawed-staircase_test_005
bounds: [-6.336, -6.336, 6.336, 6.336]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-5.544, -5.544]
object:
  shape: {cylinder: [0.169, 0.200]}
  start: [-5.016, -5.016, -2.031]
goal: {center: [5.016, 5.544], size: [0.317, 0.317], yaw: 0.305, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [12.672, 0.528, 0.4]}, pose: [0.000, -6.072]}
  - {shape: {box: [0.528, 1.056, 0.4]}, pose: [-6.072, -5.280]}
  - {shape: {box: [11.088, 0.528, 0.4]}, pose: [0.792, -5.544]}
  - {shape: {box: [8.976, 2.112, 0.4]}, pose: [1.848, -4.224]}
  - {shape: {box: [2.640, 0.528, 0.4]}, pose: [-5.016, -4.488]}
  - {shape: {box: [3.168, 2.112, 0.4]}, pose: [-4.752, -3.168]}
  - {shape: {box: [8.448, 0.528, 0.4]}, pose: [2.112, -2.904]}
  - {shape: {box: [6.336, 2.112, 0.4]}, pose: [3.168, -1.584]}
  - {shape: {box: [5.280, 0.528, 0.4]}, pose: [-3.696, -1.848]}
  - {shape: {box: [5.808, 2.112, 0.4]}, pose: [-3.432, -0.528]}
  - {shape: {box: [5.808, 0.528, 0.4]}, pose: [3.432, -0.264]}
  - {shape: {box: [3.696, 2.112, 0.4]}, pose: [4.488, 1.056]}
  - {shape: {box: [7.920, 0.528, 0.4]}, pose: [-2.376, 0.792]}
  - {shape: {box: [8.448, 2.112, 0.4]}, pose: [-2.112, 2.112]}
  - {shape: {box: [3.168, 0.528, 0.4]}, pose: [4.752, 2.376]}
  - {shape: {box: [1.056, 2.112, 0.4]}, pose: [5.808, 3.696]}
  - {shape: {box: [10.560, 0.528, 0.4]}, pose: [-1.056, 3.432]}
  - {shape: {box: [11.088, 2.112, 0.4]}, pose: [-0.792, 4.752]}
  - {shape: {box: [0.528, 1.056, 0.4]}, pose: [6.072, 5.280]}
  - {shape: {box: [12.672, 0.528, 0.4]}, pose: [0.000, 6.072]}
