# yawed-maze_test3_013: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.00, 19 yaw step(s) of 2.5 deg (grid 0.020 m, 786678 nodes expanded)
# needs a turn: the goal yaw 1.153 rad is 0.998 rad from the start yaw 0.155 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000025: agent_radius=0.250 corridor=1.38 cell=0.690 shape=stick aspect=3 object=0.407x0.136 size=7 yaw=0.155 goal_yaw=1.153 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #######
#   #..#..#
#   #.....#
#   ####.##
#   #..#..#
#   #.....#
#   #######
name: yawed-maze_test3_013
bounds: [-2.415, -2.415, 2.415, 2.415]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.690, 1.380]
object:
  shape: {box: [0.407, 0.136, 0.200]}
  start: [0.690, -1.380, 0.155]
goal: {center: [-1.380, 0.690], size: [0.414, 0.414], yaw: 1.153, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.830, 0.690, 0.4]}, pose: [0.000, -2.070]}
  - {shape: {box: [0.690, 1.380, 0.4]}, pose: [-2.070, -1.035]}
  - {shape: {box: [0.690, 1.380, 0.4]}, pose: [2.070, -1.035]}
  - {shape: {box: [0.690, 0.690, 0.4]}, pose: [0.000, -0.690]}
  - {shape: {box: [2.760, 0.690, 0.4]}, pose: [-1.035, 0.000]}
  - {shape: {box: [1.380, 0.690, 0.4]}, pose: [1.725, 0.000]}
  - {shape: {box: [0.690, 1.380, 0.4]}, pose: [-2.070, 1.035]}
  - {shape: {box: [0.690, 1.380, 0.4]}, pose: [2.070, 1.035]}
  - {shape: {box: [0.690, 0.690, 0.4]}, pose: [0.000, 1.380]}
  - {shape: {box: [4.830, 0.690, 0.4]}, pose: [0.000, 2.070]}
