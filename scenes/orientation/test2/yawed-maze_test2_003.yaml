# yawed-maze_test2_003: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 0deg, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 512153 nodes expanded)
# needs a turn: the goal yaw 2.435 rad is 1.158 rad from the start yaw 1.277 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000003: agent_radius=0.210 corridor=1.37 cell=0.575 shape=cylinder object=0.253x0.253 size=15 yaw=1.277 goal_yaw=2.435 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   ###############
#   ###############
#   #..####..#..###
#   #...........###
#   #.#####.#######
#   #.##..#..#..###
#   #.##..#.....###
#   #.##.#####.####
#   #.##..#..#.####
#   #.##.....#.####
#   #.#####.##.####
#   #..#..#..#..###
#   #.....#.....###
#   ###############
name: yawed-maze_test2_003
bounds: [-4.312, -4.312, 4.312, 4.312]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [1.725, 0.575]
object:
  shape: {cylinder: [0.127, 0.200]}
  start: [-3.450, -3.450, 1.277]
goal: {center: [0.000, 1.725], size: [0.345, 0.345], yaw: 2.435, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.625, 0.575, 0.4]}, pose: [0.000, -4.025]}
  - {shape: {box: [0.575, 6.325, 0.4]}, pose: [-4.025, -0.575]}
  - {shape: {box: [0.575, 1.150, 0.4]}, pose: [-0.575, -3.163]}
  - {shape: {box: [1.725, 1.150, 0.4]}, pose: [3.450, -3.163]}
  - {shape: {box: [0.575, 0.575, 0.4]}, pose: [-2.300, -2.875]}
  - {shape: {box: [0.575, 0.575, 0.4]}, pose: [1.150, -2.875]}
  - {shape: {box: [2.875, 0.575, 0.4]}, pose: [-1.725, -2.300]}
  - {shape: {box: [1.150, 0.575, 0.4]}, pose: [0.862, -2.300]}
  - {shape: {box: [2.300, 2.300, 0.4]}, pose: [3.162, -1.438]}
  - {shape: {box: [1.150, 2.875, 0.4]}, pose: [-2.588, -0.575]}
  - {shape: {box: [0.575, 1.150, 0.4]}, pose: [1.150, -1.438]}
  - {shape: {box: [0.575, 0.575, 0.4]}, pose: [-0.575, -1.150]}
  - {shape: {box: [2.875, 0.575, 0.4]}, pose: [0.000, -0.575]}
  - {shape: {box: [0.575, 1.150, 0.4]}, pose: [-0.575, 0.287]}
  - {shape: {box: [1.725, 1.150, 0.4]}, pose: [3.450, 0.287]}
  - {shape: {box: [0.575, 0.575, 0.4]}, pose: [1.150, 0.575]}
  - {shape: {box: [2.875, 0.575, 0.4]}, pose: [-1.725, 1.150]}
  - {shape: {box: [4.025, 0.575, 0.4]}, pose: [2.300, 1.150]}
  - {shape: {box: [1.725, 1.150, 0.4]}, pose: [3.450, 2.012]}
  - {shape: {box: [2.300, 0.575, 0.4]}, pose: [-1.438, 2.300]}
  - {shape: {box: [0.575, 0.575, 0.4]}, pose: [1.150, 2.300]}
  - {shape: {box: [8.625, 1.725, 0.4]}, pose: [0.000, 3.450]}
