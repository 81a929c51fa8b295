# yawed-staircase_test2_021: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.00, 72 yaw step(s) of 2.5 deg (grid 0.020 m, 94952 nodes expanded)
# needs a turn: the goal yaw 1.989 rad is 0.679 rad from the start yaw 2.668 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000028: agent_radius=0.120 corridor=1.50 cell=0.360 shape=box object=0.245x0.245 corners=2 run=1 yaw=2.668 goal_yaw=1.989 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###########
#   ########..#
#   #####.....#
#   #####..####
#   #####.#####
#   ####..#####
#   #.....#####
#   #..########
#   ###########
name: yawed-staircase_test2_021
bounds: [-1.980, -1.620, 1.980, 1.620]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.440, -1.080]
object:
  shape: {box: [0.245, 0.245, 0.200]}
  start: [-1.080, -0.720, 2.668]
goal: {center: [1.440, 0.720], size: [0.216, 0.216], yaw: 1.989, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.960, 0.360, 0.4]}, pose: [0.000, -1.440]}
  - {shape: {box: [0.360, 0.720, 0.4]}, pose: [-1.800, -0.900]}
  - {shape: {box: [2.880, 0.360, 0.4]}, pose: [0.540, -1.080]}
  - {shape: {box: [1.800, 1.080, 0.4]}, pose: [1.080, -0.360]}
  - {shape: {box: [1.440, 0.360, 0.4]}, pose: [-1.260, -0.360]}
  - {shape: {box: [1.800, 1.080, 0.4]}, pose: [-1.080, 0.360]}
  - {shape: {box: [1.440, 0.360, 0.4]}, pose: [1.260, 0.360]}
  - {shape: {box: [0.360, 0.720, 0.4]}, pose: [1.800, 0.900]}
  - {shape: {box: [2.880, 0.360, 0.4]}, pose: [-0.540, 1.080]}
  - {shape: {box: [3.960, 0.360, 0.4]}, pose: [0.000, 1.440]}
