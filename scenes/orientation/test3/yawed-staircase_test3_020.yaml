# yawed-staircase_test3_020: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.00, 173 yaw step(s) of 2.5 deg (grid 0.020 m, 496573 nodes expanded)
# needs a turn: the goal yaw -0.071 rad is 3.088 rad from the start yaw 3.124 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 3000029: agent_radius=0.220 corridor=1.38 cell=0.607 shape=box object=0.425x0.425 corners=4 run=3 yaw=3.124 goal_yaw=-0.071 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #####################
#   ##################..#
#   #############.......#
#   #############..######
#   #############.#######
#   #############.#######
#   #############.#######
#   ############..#######
#   #######.......#######
#   #######..############
#   #######.#############
#   #######.#############
#   #######.#############
#   ######..#############
#   #.......#############
#   #..##################
#   #####################
name: yawed-staircase_test3_020
bounds: [-6.373, -5.159, 6.373, 5.159]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-5.463, -4.249]
object:
  shape: {box: [0.425, 0.425, 0.200]}
  start: [-4.856, -3.642, 3.124]
goal: {center: [5.463, 3.642], size: [0.364, 0.364], yaw: -0.071, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [12.747, 0.607, 0.4]}, pose: [0.000, -4.856]}
  - {shape: {box: [0.607, 1.214, 0.4]}, pose: [-6.070, -3.945]}
  - {shape: {box: [10.926, 0.607, 0.4]}, pose: [0.910, -4.249]}
  - {shape: {box: [7.891, 3.035, 0.4]}, pose: [2.428, -2.428]}
  - {shape: {box: [3.642, 0.607, 0.4]}, pose: [-4.553, -3.035]}
  - {shape: {box: [4.249, 3.035, 0.4]}, pose: [-4.249, -1.214]}
  - {shape: {box: [7.284, 0.607, 0.4]}, pose: [2.732, -0.607]}
  - {shape: {box: [4.249, 3.035, 0.4]}, pose: [4.249, 1.214]}
  - {shape: {box: [7.284, 0.607, 0.4]}, pose: [-2.732, 0.607]}
  - {shape: {box: [7.891, 3.035, 0.4]}, pose: [-2.428, 2.428]}
  - {shape: {box: [3.642, 0.607, 0.4]}, pose: [4.553, 3.035]}
  - {shape: {box: [0.607, 1.214, 0.4]}, pose: [6.070, 3.946]}
  - {shape: {box: [10.926, 0.607, 0.4]}, pose: [-0.910, 4.249]}
  - {shape: {box: [12.747, 0.607, 0.4]}, pose: [0.000, 4.856]}
