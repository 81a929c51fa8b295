# yawed-maze_test2_014: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part2 side-x +0.25, 56 yaw step(s) of 2.5 deg (grid 0.020 m, 204110 nodes expanded)
# needs a turn: the goal yaw -0.751 rad is 2.562 rad from the start yaw 1.811 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000031: agent_radius=0.140 corridor=1.39 cell=0.389 shape=ell object=0.179x0.179 size=9 yaw=1.811 goal_yaw=-0.751 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #########
#   #########
#   #########
#   #..#..###
#   #..#..###
#   #.##.####
#   #..#..###
#   #.....###
#   #########
name: yawed-maze_test2_014
bounds: [-1.751, -1.751, 1.751, 1.751]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-1.167, -0.389]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.298333}}
  start: [-1.167, 0.000, 1.811]
goal: {center: [0.000, 0.000], size: [0.233, 0.233], yaw: -0.751, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.501, 0.389, 0.4]}, pose: [0.000, -1.556]}
  - {shape: {box: [0.389, 1.945, 0.4]}, pose: [-1.556, -0.389]}
  - {shape: {box: [1.167, 0.778, 0.4]}, pose: [1.167, -0.973]}
  - {shape: {box: [0.389, 0.389, 0.4]}, pose: [-0.389, -0.778]}
  - {shape: {box: [0.778, 0.389, 0.4]}, pose: [-0.584, -0.389]}
  - {shape: {box: [1.556, 0.389, 0.4]}, pose: [0.972, -0.389]}
  - {shape: {box: [0.389, 0.778, 0.4]}, pose: [-0.389, 0.194]}
  - {shape: {box: [1.167, 0.778, 0.4]}, pose: [1.167, 0.194]}
  - {shape: {box: [3.501, 1.167, 0.4]}, pose: [0.000, 1.167]}
