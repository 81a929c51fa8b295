# yawed-maze_test2_005: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.00, 118 yaw step(s) of 2.5 deg (grid 0.020 m, 618533 nodes expanded)
# needs a turn: the goal yaw -0.622 rad is 2.438 rad from the start yaw -3.060 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000008: agent_radius=0.230 corridor=1.32 cell=0.607 shape=box object=0.407x0.407 size=12 yaw=-3.060 goal_yaw=-0.622 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..#..#..###
#   #........###
#   ####.##.####
#   #..#..#.####
#   #.....#.####
#   #.#####.####
#   #..#..#..###
#   #.....#..###
#   ############
name: yawed-maze_test2_005
bounds: [-3.642, -3.642, 3.642, 3.642]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-2.124, -0.910]
object:
  shape: {box: [0.407, 0.407, 0.200]}
  start: [-0.910, 0.911, -3.060]
goal: {center: [-0.910, -2.732], size: [0.364, 0.364], yaw: -0.622, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.284, 0.607, 0.4]}, pose: [0.000, -3.338]}
  - {shape: {box: [0.607, 3.035, 0.4]}, pose: [-3.338, -1.518]}
  - {shape: {box: [0.607, 1.214, 0.4]}, pose: [0.304, -2.428]}
  - {shape: {box: [1.821, 1.214, 0.4]}, pose: [2.732, -2.428]}
  - {shape: {box: [0.607, 0.607, 0.4]}, pose: [-1.518, -2.124]}
  - {shape: {box: [3.035, 0.607, 0.4]}, pose: [-0.910, -1.518]}
  - {shape: {box: [2.428, 2.428, 0.4]}, pose: [2.428, -0.607]}
  - {shape: {box: [0.607, 1.214, 0.4]}, pose: [0.304, -0.607]}
  - {shape: {box: [0.607, 0.607, 0.4]}, pose: [-1.518, -0.304]}
  - {shape: {box: [2.428, 0.607, 0.4]}, pose: [-2.428, 0.304]}
  - {shape: {box: [1.214, 0.607, 0.4]}, pose: [0.000, 0.304]}
  - {shape: {box: [0.607, 1.214, 0.4]}, pose: [-3.338, 1.214]}
  - {shape: {box: [1.821, 1.214, 0.4]}, pose: [2.732, 1.214]}
  - {shape: {box: [0.607, 0.607, 0.4]}, pose: [-1.518, 1.517]}
  - {shape: {box: [0.607, 0.607, 0.4]}, pose: [0.304, 1.517]}
  - {shape: {box: [7.284, 1.821, 0.4]}, pose: [0.000, 2.732]}
