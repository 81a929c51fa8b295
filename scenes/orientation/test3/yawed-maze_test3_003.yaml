# yawed-maze_test3_003: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.25, 63 yaw step(s) of 2.5 deg (grid 0.020 m, 2780069 nodes expanded)
# needs a turn: the goal yaw -2.498 rad is 2.570 rad from the start yaw 0.072 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000004: agent_radius=0.250 corridor=1.45 cell=0.725 shape=box object=0.493x0.493 size=11 yaw=0.072 goal_yaw=-2.498 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###########
#   ###########
#   #..####..##
#   #........##
#   #.#####.###
#   #..#..#.###
#   #.....#.###
#   ####.##.###
#   #..#..#..##
#   #.....#..##
#   ###########
name: yawed-maze_test3_003
bounds: [-3.987, -3.987, 3.987, 3.987]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.725, 1.450]
object:
  shape: {box: [0.493, 0.493, 0.200]}
  start: [-2.900, -0.725, 0.072]
goal: {center: [1.450, -0.725], size: [0.435, 0.435], yaw: -2.498, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.975, 0.725, 0.4]}, pose: [0.000, -3.625]}
  - {shape: {box: [0.725, 1.450, 0.4]}, pose: [-3.625, -2.537]}
  - {shape: {box: [0.725, 1.450, 0.4]}, pose: [0.725, -2.537]}
  - {shape: {box: [1.450, 1.450, 0.4]}, pose: [3.263, -2.537]}
  - {shape: {box: [0.725, 0.725, 0.4]}, pose: [-1.450, -2.175]}
  - {shape: {box: [2.900, 0.725, 0.4]}, pose: [-2.537, -1.450]}
  - {shape: {box: [1.450, 0.725, 0.4]}, pose: [0.362, -1.450]}
  - {shape: {box: [2.175, 2.900, 0.4]}, pose: [2.900, -0.362]}
  - {shape: {box: [0.725, 3.625, 0.4]}, pose: [-3.625, 0.725]}
  - {shape: {box: [0.725, 1.450, 0.4]}, pose: [0.725, -0.362]}
  - {shape: {box: [0.725, 0.725, 0.4]}, pose: [-1.450, 0.000]}
  - {shape: {box: [3.625, 0.725, 0.4]}, pose: [-0.725, 0.725]}
  - {shape: {box: [1.450, 1.450, 0.4]}, pose: [3.263, 1.812]}
  - {shape: {box: [2.900, 0.725, 0.4]}, pose: [-0.362, 2.175]}
  - {shape: {box: [7.975, 1.450, 0.4]}, pose: [0.000, 3.263]}
