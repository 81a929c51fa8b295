# yawed-staircase_test_002: orientation test problem of `regrasp scenes --family yawed-staircase --set test` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 180deg, 129 yaw step(s) of 2.5 deg (grid 0.020 m, 121925 nodes expanded)
# needs a turn: the goal yaw 1.106 rad is 0.510 rad from the start yaw 0.596 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 1000002: agent_radius=0.100 corridor=1.36 cell=0.272 shape=cylinder object=0.180x0.180 corners=5 run=2 yaw=0.596 goal_yaw=1.106 yaw_tolerance=0.200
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
name: yawed-staircase_test_002
bounds: [-2.584, -2.584, 2.584, 2.584]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-1.904, -2.176]
object:
  shape: {cylinder: [0.090, 0.200]}
  start: [-1.904, -1.904, 0.596]
goal: {center: [1.904, 2.176], size: [0.163, 0.163], yaw: 1.106, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.168, 0.272, 0.4]}, pose: [0.000, -2.448]}
  - {shape: {box: [0.272, 0.544, 0.4]}, pose: [-2.448, -2.040]}
  - {shape: {box: [4.352, 0.272, 0.4]}, pose: [0.408, -2.176]}
  - {shape: {box: [3.264, 1.088, 0.4]}, pose: [0.952, -1.496]}
  - {shape: {box: [1.360, 0.272, 0.4]}, pose: [-1.904, -1.632]}
  - {shape: {box: [1.632, 1.088, 0.4]}, pose: [-1.768, -0.952]}
  - {shape: {box: [2.992, 0.272, 0.4]}, pose: [1.088, -0.816]}
  - {shape: {box: [1.904, 1.088, 0.4]}, pose: [1.632, -0.136]}
  - {shape: {box: [2.720, 0.272, 0.4]}, pose: [-1.224, -0.272]}
  - {shape: {box: [2.992, 1.088, 0.4]}, pose: [-1.088, 0.408]}
  - {shape: {box: [1.632, 0.272, 0.4]}, pose: [1.768, 0.544]}
  - {shape: {box: [0.544, 1.088, 0.4]}, pose: [2.312, 1.224]}
  - {shape: {box: [4.080, 0.272, 0.4]}, pose: [-0.544, 1.088]}
  - {shape: {box: [4.352, 1.088, 0.4]}, pose: [-0.408, 1.768]}
  - {shape: {box: [0.272, 0.544, 0.4]}, pose: [2.448, 2.040]}
  - {shape: {box: [5.168, 0.272, 0.4]}, pose: [0.000, 2.448]}
