# yawed-maze_test3_012: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 0deg, 66 yaw step(s) of 2.5 deg (grid 0.020 m, 761283 nodes expanded)
# needs a turn: the goal yaw -1.340 rad is 1.319 rad from the start yaw -0.021 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000024: agent_radius=0.200 corridor=1.44 cell=0.576 shape=cylinder object=0.305x0.305 size=10 yaw=-0.021 goal_yaw=-1.340 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #..#..#..#
#   #..#.....#
#   #.##.##.##
#   #..#..#.##
#   #.....#.##
#   #.#####.##
#   #..#..#..#
#   #..#.....#
#   ##########
name: yawed-maze_test3_012
bounds: [-2.880, -2.880, 2.880, 2.880]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-0.288, -0.288]
object:
  shape: {cylinder: [0.152, 0.200]}
  start: [1.440, -2.016, -0.021]
goal: {center: [-2.016, -0.288], size: [0.346, 0.346], yaw: -1.340, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.760, 0.576, 0.4]}, pose: [0.000, -2.592]}
  - {shape: {box: [0.576, 4.608, 0.4]}, pose: [-2.592, 0.000]}
  - {shape: {box: [0.576, 1.152, 0.4]}, pose: [-0.864, -1.728]}
  - {shape: {box: [0.576, 1.152, 0.4]}, pose: [2.592, -1.728]}
  - {shape: {box: [0.576, 0.576, 0.4]}, pose: [0.864, -1.440]}
  - {shape: {box: [2.880, 0.576, 0.4]}, pose: [-0.288, -0.864]}
  - {shape: {box: [1.152, 2.304, 0.4]}, pose: [2.304, 0.000]}
  - {shape: {box: [0.576, 1.152, 0.4]}, pose: [0.864, 0.000]}
  - {shape: {box: [0.576, 0.576, 0.4]}, pose: [-0.864, 0.288]}
  - {shape: {box: [1.152, 0.576, 0.4]}, pose: [-1.152, 0.864]}
  - {shape: {box: [1.152, 0.576, 0.4]}, pose: [0.576, 0.864]}
  - {shape: {box: [0.576, 1.152, 0.4]}, pose: [-0.864, 1.728]}
  - {shape: {box: [0.576, 1.152, 0.4]}, pose: [2.592, 1.728]}
  - {shape: {box: [0.576, 0.576, 0.4]}, pose: [0.864, 2.016]}
  - {shape: {box: [5.760, 0.576, 0.4]}, pose: [0.000, 2.592]}
