# yawed-maze_test3_001: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.25, 175 yaw step(s) of 2.5 deg (grid 0.020 m, 480873 nodes expanded)
# needs a turn: the goal yaw 2.313 rad is 0.989 rad from the start yaw 1.324 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000002: agent_radius=0.140 corridor=1.30 cell=0.364 shape=box object=0.248x0.248 size=15 yaw=1.324 goal_yaw=2.313 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   ###############
#   ###############
#   #..#######..###
#   #...........###
#   #.########.####
#   #..#..#..#.####
#   #.....#..#.####
#   ####.##.##.####
#   #..#..#..#.####
#   #........#.####
#   #.########.####
#   #..#..#..#..###
#   #.....#.....###
#   ###############
name: yawed-maze_test3_001
bounds: [-2.730, -2.730, 2.730, 2.730]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [0.000, -0.364]
object:
  shape: {box: [0.248, 0.248, 0.200]}
  start: [1.092, -2.184, 1.324]
goal: {center: [-1.092, -1.092], size: [0.218, 0.218], yaw: 2.313, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.460, 0.364, 0.4]}, pose: [0.000, -2.548]}
  - {shape: {box: [0.364, 1.820, 0.4]}, pose: [-2.548, -1.456]}
  - {shape: {box: [0.364, 0.728, 0.4]}, pose: [-0.364, -2.002]}
  - {shape: {box: [1.092, 0.728, 0.4]}, pose: [2.184, -2.002]}
  - {shape: {box: [0.364, 0.364, 0.4]}, pose: [-1.456, -1.820]}
  - {shape: {box: [0.364, 0.364, 0.4]}, pose: [0.728, -1.820]}
  - {shape: {box: [2.912, 0.364, 0.4]}, pose: [-0.546, -1.456]}
  - {shape: {box: [1.456, 2.548, 0.4]}, pose: [2.002, -0.364]}
  - {shape: {box: [0.364, 0.728, 0.4]}, pose: [0.728, -0.910]}
  - {shape: {box: [0.364, 0.364, 0.4]}, pose: [-1.456, -0.728]}
  - {shape: {box: [0.364, 0.364, 0.4]}, pose: [-0.364, -0.728]}
  - {shape: {box: [1.456, 0.364, 0.4]}, pose: [-2.002, -0.364]}
  - {shape: {box: [0.728, 0.364, 0.4]}, pose: [-0.546, -0.364]}
  - {shape: {box: [0.728, 0.364, 0.4]}, pose: [0.546, -0.364]}
  - {shape: {box: [0.364, 1.820, 0.4]}, pose: [-2.548, 0.728]}
  - {shape: {box: [0.364, 0.728, 0.4]}, pose: [-0.364, 0.182]}
  - {shape: {box: [0.364, 0.728, 0.4]}, pose: [0.728, 0.182]}
  - {shape: {box: [0.364, 0.364, 0.4]}, pose: [-1.456, 0.364]}
  - {shape: {box: [2.912, 0.364, 0.4]}, pose: [-0.546, 0.728]}
  - {shape: {box: [1.092, 0.728, 0.4]}, pose: [2.184, 1.274]}
  - {shape: {box: [2.548, 0.364, 0.4]}, pose: [-0.364, 1.456]}
  - {shape: {box: [5.460, 1.092, 0.4]}, pose: [0.000, 2.184]}
