# yawed-maze_test2_016: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 34 yaw step(s) of 2.5 deg (grid 0.020 m, 684064 nodes expanded)
# needs a turn: no
# yawed-maze seed 2000034: agent_radius=0.250 corridor=1.35 cell=0.675 shape=box object=0.358x0.358 size=10 yaw=0.508 goal_yaw=0.516 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #..####..#
#   #........#
#   #.#####.##
#   #.##..#.##
#   #.##..#.##
#   #.##.##.##
#   #..#..#..#
#   #.....#..#
#   ##########
name: yawed-maze_test2_016
bounds: [-3.375, -3.375, 3.375, 3.375]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [2.363, -2.362]
object:
  shape: {box: [0.358, 0.358, 0.200]}
  start: [-2.362, 1.688, 0.508]
goal: {center: [1.688, -2.362], size: [0.405, 0.405], yaw: 0.516, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.750, 0.675, 0.4]}, pose: [0.000, -3.038]}
  - {shape: {box: [0.675, 5.400, 0.4]}, pose: [-3.038, 0.000]}
  - {shape: {box: [0.675, 1.350, 0.4]}, pose: [1.013, -2.025]}
  - {shape: {box: [0.675, 1.350, 0.4]}, pose: [3.038, -2.025]}
  - {shape: {box: [0.675, 0.675, 0.4]}, pose: [-1.012, -1.688]}
  - {shape: {box: [1.350, 2.025, 0.4]}, pose: [-1.350, -0.337]}
  - {shape: {box: [1.350, 0.675, 0.4]}, pose: [0.675, -1.012]}
  - {shape: {box: [1.350, 2.700, 0.4]}, pose: [2.700, 0.000]}
  - {shape: {box: [0.675, 1.350, 0.4]}, pose: [1.013, 0.000]}
  - {shape: {box: [3.375, 0.675, 0.4]}, pose: [-0.337, 1.013]}
  - {shape: {box: [0.675, 1.350, 0.4]}, pose: [3.038, 2.025]}
  - {shape: {box: [2.700, 0.675, 0.4]}, pose: [0.000, 2.363]}
  - {shape: {box: [6.750, 0.675, 0.4]}, pose: [0.000, 3.038]}
