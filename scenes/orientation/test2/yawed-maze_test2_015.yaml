# yawed-maze_test2_015: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 497433 nodes expanded)
# needs a turn: the goal yaw 0.400 rad is 2.594 rad from the start yaw 2.994 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000033: agent_radius=0.190 corridor=1.34 cell=0.509 shape=stick aspect=3 object=0.098x0.295 size=16 yaw=2.994 goal_yaw=0.400 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ################
#   #..#..#######..#
#   #..............#
#   ####.########.##
#   #..#..#..#..#..#
#   #.....#.....#..#
#   #.#####.##.#####
#   #..#..#.##..#..#
#   #.....#.##.....#
#   ####.##.#####.##
#   #..#..#.##..#..#
#   #.....#.##.....#
#   #.#####.##.##.##
#   #..####..#..#..#
#   #........#..#..#
#   ################
name: yawed-maze_test2_015
bounds: [-4.072, -4.072, 4.072, 4.072]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [1.272, -1.272]
object:
  shape: {box: [0.098, 0.295, 0.200]}
  start: [-0.255, -1.781, 2.994]
goal: {center: [-3.308, -1.781], size: [0.305, 0.305], yaw: 0.400, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.144, 0.509, 0.4]}, pose: [0.000, -3.817]}
  - {shape: {box: [0.509, 2.545, 0.4]}, pose: [-3.817, -2.290]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [0.763, -3.054]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [2.290, -3.054]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [3.817, -3.054]}
  - {shape: {box: [2.036, 0.509, 0.4]}, pose: [-1.527, -2.800]}
  - {shape: {box: [2.545, 0.509, 0.4]}, pose: [-1.781, -2.290]}
  - {shape: {box: [1.018, 1.527, 0.4]}, pose: [0.509, -1.781]}
  - {shape: {box: [1.018, 0.509, 0.4]}, pose: [2.036, -2.290]}
  - {shape: {box: [1.018, 0.509, 0.4]}, pose: [3.563, -2.290]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [-0.764, -1.527]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [3.817, -1.527]}
  - {shape: {box: [0.509, 0.509, 0.4]}, pose: [-2.290, -1.272]}
  - {shape: {box: [0.509, 0.509, 0.4]}, pose: [2.290, -1.272]}
  - {shape: {box: [2.036, 0.509, 0.4]}, pose: [-3.054, -0.764]}
  - {shape: {box: [1.018, 0.509, 0.4]}, pose: [-1.018, -0.764]}
  - {shape: {box: [2.545, 0.509, 0.4]}, pose: [1.272, -0.764]}
  - {shape: {box: [1.018, 0.509, 0.4]}, pose: [3.563, -0.764]}
  - {shape: {box: [0.509, 2.545, 0.4]}, pose: [-3.817, 0.763]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [-0.764, 0.000]}
  - {shape: {box: [1.018, 1.527, 0.4]}, pose: [0.509, 0.255]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [3.817, 0.000]}
  - {shape: {box: [0.509, 0.509, 0.4]}, pose: [-2.290, 0.255]}
  - {shape: {box: [0.509, 0.509, 0.4]}, pose: [2.290, 0.255]}
  - {shape: {box: [2.545, 0.509, 0.4]}, pose: [-1.781, 0.763]}
  - {shape: {box: [2.545, 0.509, 0.4]}, pose: [2.800, 0.763]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [-0.764, 1.527]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [2.290, 1.527]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [3.817, 1.527]}
  - {shape: {box: [0.509, 0.509, 0.4]}, pose: [-2.290, 1.782]}
  - {shape: {box: [0.509, 0.509, 0.4]}, pose: [0.763, 1.782]}
  - {shape: {box: [2.036, 0.509, 0.4]}, pose: [-3.054, 2.290]}
  - {shape: {box: [4.072, 0.509, 0.4]}, pose: [0.509, 2.290]}
  - {shape: {box: [1.018, 0.509, 0.4]}, pose: [3.563, 2.290]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [-3.817, 3.054]}
  - {shape: {box: [0.509, 1.018, 0.4]}, pose: [3.817, 3.054]}
  - {shape: {box: [0.509, 0.509, 0.4]}, pose: [-2.290, 3.309]}
  - {shape: {box: [3.563, 0.509, 0.4]}, pose: [0.763, 3.309]}
  - {shape: {box: [8.144, 0.509, 0.4]}, pose: [0.000, 3.817]}
