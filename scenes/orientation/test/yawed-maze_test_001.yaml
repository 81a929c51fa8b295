# yawed-maze_test_001: orientation test problem of `regrasp scenes --family yawed-maze --set test` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x -0.25, 19 yaw step(s) of 2.5 deg (grid 0.020 m, 162402 nodes expanded)
# needs a turn: the goal yaw -2.144 rad is 0.837 rad from the start yaw -2.981 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 1000002: agent_radius=0.190 corridor=1.30 cell=0.494 shape=stick aspect=3 object=0.232x0.077 size=10 yaw=-2.981 goal_yaw=-2.144 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #..####..#
#   #........#
#   #.#####.##
#   #..#..#.##
#   #.....#.##
#   #######.##
#   #..####..#
#   #........#
#   ##########
name: yawed-maze_test_001
bounds: [-2.470, -2.470, 2.470, 2.470]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-1.729, -1.729]
object:
  shape: {box: [0.232, 0.077, 0.200]}
  start: [1.235, -1.729, -2.981]
goal: {center: [1.235, 1.235], size: [0.296, 0.296], yaw: -2.144, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.940, 0.494, 0.4]}, pose: [0.000, -2.223]}
  - {shape: {box: [0.494, 0.988, 0.4]}, pose: [-2.223, -1.482]}
  - {shape: {box: [0.494, 0.988, 0.4]}, pose: [2.223, -1.482]}
  - {shape: {box: [1.976, 0.494, 0.4]}, pose: [0.000, -1.235]}
  - {shape: {box: [3.458, 0.494, 0.4]}, pose: [-0.741, -0.741]}
  - {shape: {box: [0.988, 1.976, 0.4]}, pose: [1.976, 0.000]}
  - {shape: {box: [0.494, 2.470, 0.4]}, pose: [-2.223, 0.741]}
  - {shape: {box: [0.494, 0.988, 0.4]}, pose: [0.741, 0.000]}
  - {shape: {box: [0.494, 0.494, 0.4]}, pose: [-0.741, 0.247]}
  - {shape: {box: [2.470, 0.494, 0.4]}, pose: [-0.247, 0.741]}
  - {shape: {box: [0.494, 0.988, 0.4]}, pose: [2.223, 1.482]}
  - {shape: {box: [1.976, 0.494, 0.4]}, pose: [0.000, 1.729]}
  - {shape: {box: [4.940, 0.494, 0.4]}, pose: [0.000, 2.223]}
