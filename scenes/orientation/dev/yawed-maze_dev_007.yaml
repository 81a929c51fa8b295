# yawed-maze_dev_007: orientation dev problem of `regrasp scenes --family yawed-maze --set dev` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 180deg, 12 yaw step(s) of 2.5 deg (grid 0.020 m, 529424 nodes expanded)
# needs a turn: the goal yaw -2.066 rad is 0.417 rad from the start yaw -2.483 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 11: agent_radius=0.130 corridor=1.38 cell=0.359 shape=cylinder object=0.165x0.165 size=12 yaw=-2.483 goal_yaw=-2.066 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..####..###
#   #........###
#   #######.####
#   #..#..#.####
#   #.....#.####
#   #.##.##.####
#   #..#..#..###
#   #..#.....###
#   ############
name: yawed-maze_dev_007
bounds: [-2.154, -2.154, 2.154, 2.154]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [0.538, 0.897]
object:
  shape: {cylinder: [0.083, 0.200]}
  start: [-0.538, -1.615, -2.483]
goal: {center: [0.538, -0.538], size: [0.215, 0.215], yaw: -2.066, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.308, 0.359, 0.4]}, pose: [0.000, -1.974]}
  - {shape: {box: [0.359, 1.795, 0.4]}, pose: [-1.974, -0.897]}
  - {shape: {box: [0.359, 0.718, 0.4]}, pose: [-0.897, -1.436]}
  - {shape: {box: [1.077, 0.718, 0.4]}, pose: [1.615, -1.436]}
  - {shape: {box: [0.359, 0.359, 0.4]}, pose: [0.179, -1.256]}
  - {shape: {box: [0.718, 0.359, 0.4]}, pose: [-1.077, -0.897]}
  - {shape: {box: [0.718, 0.359, 0.4]}, pose: [0.000, -0.897]}
  - {shape: {box: [1.436, 1.436, 0.4]}, pose: [1.436, -0.359]}
  - {shape: {box: [0.359, 0.718, 0.4]}, pose: [0.179, -0.359]}
  - {shape: {box: [0.359, 0.359, 0.4]}, pose: [-0.897, -0.179]}
  - {shape: {box: [2.513, 0.359, 0.4]}, pose: [-0.897, 0.179]}
  - {shape: {box: [0.359, 0.718, 0.4]}, pose: [-1.974, 0.718]}
  - {shape: {box: [1.077, 0.718, 0.4]}, pose: [1.615, 0.718]}
  - {shape: {box: [1.436, 0.359, 0.4]}, pose: [-0.359, 0.897]}
  - {shape: {box: [4.308, 1.077, 0.4]}, pose: [0.000, 1.615]}
