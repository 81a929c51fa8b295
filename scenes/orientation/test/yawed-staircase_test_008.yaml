# yawed-staircase_test_008: orientation test problem of `regrasp scenes --family yawed-staircase --set test` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 270deg, 84 yaw step(s) of 2.5 deg (grid 0.020 m, 106477 nodes expanded)
# needs a turn: the goal yaw 0.316 rad is 1.669 rad from the start yaw -1.353 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 1000010: agent_radius=0.140 corridor=1.16 cell=0.325 shape=cylinder object=0.189x0.189 corners=3 run=2 yaw=-1.353 goal_yaw=0.316 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   ###########..#
#   ###########..#
#   ###########.##
#   ###########.##
#   ##########..##
#   ######......##
#   ######..######
#   ######.#######
#   ######.#######
#   #####..#######
#   #......#######
#   #..###########
#   ##############
name: yawed-staircase_test_008
bounds: [-2.275, -2.275, 2.275, 2.275]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-1.787, -1.462]
object:
  shape: {cylinder: [0.095, 0.200]}
  start: [-1.462, -1.462, -1.353]
goal: {center: [1.463, 1.788], size: [0.195, 0.195], yaw: 0.316, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.550, 0.325, 0.4]}, pose: [0.000, -2.112]}
  - {shape: {box: [0.325, 0.650, 0.4]}, pose: [-2.112, -1.625]}
  - {shape: {box: [3.575, 0.325, 0.4]}, pose: [0.488, -1.787]}
  - {shape: {box: [2.275, 1.300, 0.4]}, pose: [1.138, -0.975]}
  - {shape: {box: [1.625, 0.325, 0.4]}, pose: [-1.462, -1.137]}
  - {shape: {box: [1.950, 1.300, 0.4]}, pose: [-1.300, -0.325]}
  - {shape: {box: [1.950, 0.325, 0.4]}, pose: [1.300, -0.162]}
  - {shape: {box: [0.650, 1.300, 0.4]}, pose: [1.950, 0.650]}
  - {shape: {box: [3.250, 0.325, 0.4]}, pose: [-0.650, 0.488]}
  - {shape: {box: [3.575, 1.300, 0.4]}, pose: [-0.487, 1.300]}
  - {shape: {box: [0.325, 0.650, 0.4]}, pose: [2.113, 1.625]}
  - {shape: {box: [4.550, 0.325, 0.4]}, pose: [0.000, 2.113]}
