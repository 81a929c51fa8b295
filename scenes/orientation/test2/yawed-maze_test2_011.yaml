# yawed-maze_test2_011: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 163 yaw step(s) of 2.5 deg (grid 0.020 m, 538970 nodes expanded)
# needs a turn: the goal yaw 2.113 rad is 1.621 rad from the start yaw 0.492 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000028: agent_radius=0.250 corridor=1.22 cell=0.610 shape=ell object=0.415x0.415 size=10 yaw=0.492 goal_yaw=2.113 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #..#..#..#
#   #.....#..#
#   #.#####.##
#   #..#..#.##
#   #.....#.##
#   ####.##.##
#   #..#..#..#
#   #........#
#   ##########
name: yawed-maze_test2_011
bounds: [-3.050, -3.050, 3.050, 3.050]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.305, -2.135]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.691667}}
  start: [-2.135, -2.135, 0.492]
goal: {center: [-0.305, 1.525], size: [0.366, 0.366], yaw: 2.113, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.100, 0.610, 0.4]}, pose: [0.000, -2.745]}
  - {shape: {box: [0.610, 1.220, 0.4]}, pose: [-2.745, -1.830]}
  - {shape: {box: [0.610, 1.220, 0.4]}, pose: [2.745, -1.830]}
  - {shape: {box: [0.610, 0.610, 0.4]}, pose: [-0.915, -1.525]}
  - {shape: {box: [0.610, 0.610, 0.4]}, pose: [0.915, -1.525]}
  - {shape: {box: [2.440, 0.610, 0.4]}, pose: [-1.830, -0.915]}
  - {shape: {box: [1.220, 0.610, 0.4]}, pose: [0.610, -0.915]}
  - {shape: {box: [1.220, 2.440, 0.4]}, pose: [2.440, 0.000]}
  - {shape: {box: [0.610, 3.050, 0.4]}, pose: [-2.745, 0.915]}
  - {shape: {box: [0.610, 1.220, 0.4]}, pose: [0.915, 0.000]}
  - {shape: {box: [0.610, 0.610, 0.4]}, pose: [-0.915, 0.305]}
  - {shape: {box: [3.050, 0.610, 0.4]}, pose: [-0.305, 0.915]}
  - {shape: {box: [0.610, 1.220, 0.4]}, pose: [0.915, 1.830]}
  - {shape: {box: [0.610, 1.220, 0.4]}, pose: [2.745, 1.830]}
  - {shape: {box: [0.610, 0.610, 0.4]}, pose: [-0.915, 2.135]}
  - {shape: {box: [6.100, 0.610, 0.4]}, pose: [0.000, 2.745]}
