# yawed-maze_test2_018: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.25, 20 yaw step(s) of 2.5 deg (grid 0.020 m, 1044980 nodes expanded)
# needs a turn: no
# yawed-maze seed 2000036: agent_radius=0.230 corridor=1.40 cell=0.644 shape=stick aspect=3 object=0.399x0.133 size=15 yaw=2.040 goal_yaw=2.215 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   ###############
#   ###############
#   #..#######..###
#   #...........###
#   #.########.####
#   #.##..####..###
#   #.##........###
#   #.##.#####.####
#   #.##..#..#.####
#   #.##.....#.####
#   #.#####.##.####
#   #..#..#..#..###
#   #.....#..#..###
#   ###############
name: yawed-maze_test2_018
bounds: [-4.830, -4.830, 4.830, 4.830]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [0.000, -1.932]
object:
  shape: {box: [0.399, 0.133, 0.200]}
  start: [1.932, 0.000, 2.040]
goal: {center: [-1.932, 1.932], size: [0.386, 0.386], yaw: 2.215, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [9.660, 0.644, 0.4]}, pose: [0.000, -4.508]}
  - {shape: {box: [0.644, 7.084, 0.4]}, pose: [-4.508, -0.644]}
  - {shape: {box: [0.644, 1.288, 0.4]}, pose: [-0.644, -3.542]}
  - {shape: {box: [0.644, 1.288, 0.4]}, pose: [1.288, -3.542]}
  - {shape: {box: [1.932, 1.288, 0.4]}, pose: [3.864, -3.542]}
  - {shape: {box: [0.644, 0.644, 0.4]}, pose: [-2.576, -3.220]}
  - {shape: {box: [3.220, 0.644, 0.4]}, pose: [-1.932, -2.576]}
  - {shape: {box: [1.288, 0.644, 0.4]}, pose: [0.966, -2.576]}
  - {shape: {box: [2.576, 2.576, 0.4]}, pose: [3.542, -1.610]}
  - {shape: {box: [1.288, 3.220, 0.4]}, pose: [-2.898, -0.644]}
  - {shape: {box: [0.644, 1.288, 0.4]}, pose: [1.288, -1.610]}
  - {shape: {box: [0.644, 0.644, 0.4]}, pose: [-0.644, -1.288]}
  - {shape: {box: [3.220, 0.644, 0.4]}, pose: [0.000, -0.644]}
  - {shape: {box: [1.932, 1.288, 0.4]}, pose: [3.864, 0.322]}
  - {shape: {box: [2.576, 0.644, 0.4]}, pose: [0.322, 0.644]}
  - {shape: {box: [5.152, 0.644, 0.4]}, pose: [-0.966, 1.288]}
  - {shape: {box: [2.576, 0.644, 0.4]}, pose: [3.542, 1.288]}
  - {shape: {box: [1.932, 1.288, 0.4]}, pose: [3.864, 2.254]}
  - {shape: {box: [4.508, 0.644, 0.4]}, pose: [-0.644, 2.576]}
  - {shape: {box: [9.660, 1.932, 0.4]}, pose: [0.000, 3.864]}
