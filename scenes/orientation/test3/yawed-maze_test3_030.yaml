# yawed-maze_test3_030: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 55 yaw step(s) of 2.5 deg (grid 0.020 m, 107540 nodes expanded)
# needs a turn: the goal yaw -1.668 rad is 2.558 rad from the start yaw 0.890 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000051: agent_radius=0.110 corridor=1.34 cell=0.295 shape=stick aspect=2 object=0.080x0.159 size=7 yaw=0.890 goal_yaw=-1.668 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #######
#   #..#..#
#   #..#..#
#   #.##.##
#   #..#..#
#   #.....#
#   #######
name: yawed-maze_test3_030
bounds: [-1.032, -1.032, 1.032, 1.032]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [0.295, 0.590]
object:
  shape: {box: [0.080, 0.159, 0.200]}
  start: [-0.590, -0.590, 0.890]
goal: {center: [0.295, 0.295], size: [0.177, 0.177], yaw: -1.668, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [2.065, 0.295, 0.4]}, pose: [0.000, -0.885]}
  - {shape: {box: [0.295, 1.475, 0.4]}, pose: [-0.885, 0.000]}
  - {shape: {box: [0.295, 0.590, 0.4]}, pose: [0.885, -0.443]}
  - {shape: {box: [0.295, 0.295, 0.4]}, pose: [0.000, -0.295]}
  - {shape: {box: [0.590, 0.295, 0.4]}, pose: [-0.147, 0.000]}
  - {shape: {box: [0.590, 0.295, 0.4]}, pose: [0.738, 0.000]}
  - {shape: {box: [0.295, 0.590, 0.4]}, pose: [0.000, 0.442]}
  - {shape: {box: [0.295, 0.590, 0.4]}, pose: [0.885, 0.442]}
  - {shape: {box: [2.065, 0.295, 0.4]}, pose: [0.000, 0.885]}
