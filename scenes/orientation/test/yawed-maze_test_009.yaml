# yawed-maze_test_009: orientation test problem of `regrasp scenes --family yawed-maze --set test` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 43 yaw step(s) of 2.5 deg (grid 0.020 m, 617260 nodes expanded)
# needs a turn: the goal yaw 1.573 rad is 1.113 rad from the start yaw 0.460 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 1000017: agent_radius=0.160 corridor=1.42 cell=0.454 shape=box object=0.191x0.191 size=14 yaw=0.460 goal_yaw=1.573 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   ##############
#   #..#######..##
#   #...........##
#   #.########.###
#   #.##..####..##
#   #.##........##
#   #.########.###
#   #..####..#.###
#   #........#.###
#   #.#####.##.###
#   #..#..#..#..##
#   #..#.....#..##
#   ##############
name: yawed-maze_test_009
bounds: [-3.178, -3.178, 3.178, 3.178]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-2.497, -0.227]
object:
  shape: {box: [0.191, 0.191, 0.200]}
  start: [1.589, -2.497, 0.460]
goal: {center: [-2.497, -2.497], size: [0.272, 0.272], yaw: 1.573, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.356, 0.454, 0.4]}, pose: [0.000, -2.951]}
  - {shape: {box: [0.454, 4.994, 0.4]}, pose: [-2.951, -0.227]}
  - {shape: {box: [0.454, 0.908, 0.4]}, pose: [-1.589, -2.270]}
  - {shape: {box: [0.454, 0.908, 0.4]}, pose: [1.135, -2.270]}
  - {shape: {box: [0.908, 0.908, 0.4]}, pose: [2.724, -2.270]}
  - {shape: {box: [0.454, 0.454, 0.4]}, pose: [-0.227, -2.043]}
  - {shape: {box: [2.270, 0.454, 0.4]}, pose: [-1.135, -1.589]}
  - {shape: {box: [0.908, 0.454, 0.4]}, pose: [0.908, -1.589]}
  - {shape: {box: [1.362, 1.816, 0.4]}, pose: [2.497, -0.908]}
  - {shape: {box: [0.454, 0.908, 0.4]}, pose: [1.135, -0.908]}
  - {shape: {box: [1.816, 0.454, 0.4]}, pose: [-0.908, -0.681]}
  - {shape: {box: [3.632, 0.454, 0.4]}, pose: [-0.454, -0.227]}
  - {shape: {box: [0.908, 0.908, 0.4]}, pose: [-1.816, 0.454]}
  - {shape: {box: [0.908, 0.908, 0.4]}, pose: [2.724, 0.454]}
  - {shape: {box: [1.816, 0.454, 0.4]}, pose: [0.454, 0.681]}
  - {shape: {box: [3.632, 0.454, 0.4]}, pose: [-0.454, 1.135]}
  - {shape: {box: [1.362, 0.454, 0.4]}, pose: [2.497, 1.135]}
  - {shape: {box: [0.908, 0.908, 0.4]}, pose: [2.724, 1.816]}
  - {shape: {box: [3.178, 0.454, 0.4]}, pose: [-0.227, 2.043]}
  - {shape: {box: [6.356, 0.908, 0.4]}, pose: [0.000, 2.724]}
