# yawed-maze_test3_011: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 55 yaw step(s) of 2.5 deg (grid 0.020 m, 246438 nodes expanded)
# needs a turn: the goal yaw -1.958 rad is 2.319 rad from the start yaw 2.006 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000023: agent_radius=0.190 corridor=1.16 cell=0.441 shape=box object=0.185x0.185 size=10 yaw=2.006 goal_yaw=-1.958 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #..####..#
#   #........#
#   #.########
#   #..####..#
#   #........#
#   #.########
#   #..####..#
#   #........#
#   ##########
name: yawed-maze_test3_011
bounds: [-2.205, -2.205, 2.205, 2.205]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-1.103, 0.220]
object:
  shape: {box: [0.185, 0.185, 0.200]}
  start: [-1.544, -0.221, 2.006]
goal: {center: [1.103, -1.544], size: [0.265, 0.265], yaw: -1.958, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.410, 0.441, 0.4]}, pose: [0.000, -1.985]}
  - {shape: {box: [0.441, 3.528, 0.4]}, pose: [-1.985, 0.000]}
  - {shape: {box: [0.441, 0.882, 0.4]}, pose: [1.984, -1.323]}
  - {shape: {box: [1.764, 0.441, 0.4]}, pose: [0.000, -1.103]}
  - {shape: {box: [3.528, 0.441, 0.4]}, pose: [0.441, -0.661]}
  - {shape: {box: [0.441, 0.882, 0.4]}, pose: [1.984, 0.000]}
  - {shape: {box: [1.764, 0.441, 0.4]}, pose: [0.000, 0.220]}
  - {shape: {box: [3.528, 0.441, 0.4]}, pose: [0.441, 0.661]}
  - {shape: {box: [0.441, 0.882, 0.4]}, pose: [1.984, 1.323]}
  - {shape: {box: [1.764, 0.441, 0.4]}, pose: [0.000, 1.543]}
  - {shape: {box: [4.410, 0.441, 0.4]}, pose: [0.000, 1.984]}
