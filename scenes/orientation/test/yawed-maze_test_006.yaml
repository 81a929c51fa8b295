# yawed-maze_test_006: orientation test problem of `regrasp scenes --family yawed-maze --set test` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 80 yaw step(s) of 2.5 deg (grid 0.020 m, 689538 nodes expanded)
# needs a turn: the goal yaw 2.668 rad is 1.380 rad from the start yaw 1.288 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 1000010: agent_radius=0.170 corridor=1.46 cell=0.496 shape=box object=0.312x0.312 size=17 yaw=1.288 goal_yaw=2.668 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #################
#   #################
#   #..#..####..#..##
#   #...........#..##
#   #.##.#####.##.###
#   #.##.##..#..#.###
#   #.##.##.....#.###
#   #.##.##.#####.###
#   #.##.##..####..##
#   #.##.##........##
#   #.##.############
#   #.##..#..#..#..##
#   #.##.....#.....##
#   #.#####.##.##.###
#   #..#..#..#..#..##
#   #.....#.....#..##
#   #################
name: yawed-maze_test_006
bounds: [-4.216, -4.216, 4.216, 4.216]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-0.496, -0.496]
object:
  shape: {box: [0.312, 0.312, 0.200]}
  start: [-0.496, -3.472, 1.288]
goal: {center: [0.992, 2.480], size: [0.298, 0.298], yaw: 2.668, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.432, 0.496, 0.4]}, pose: [0.000, -3.968]}
  - {shape: {box: [0.496, 6.944, 0.4]}, pose: [-3.968, -0.248]}
  - {shape: {box: [0.496, 0.992, 0.4]}, pose: [-0.992, -3.224]}
  - {shape: {box: [0.496, 0.992, 0.4]}, pose: [1.984, -3.224]}
  - {shape: {box: [0.992, 0.992, 0.4]}, pose: [3.720, -3.224]}
  - {shape: {box: [0.496, 0.496, 0.4]}, pose: [-2.480, -2.976]}
  - {shape: {box: [0.496, 0.496, 0.4]}, pose: [0.496, -2.976]}
  - {shape: {box: [2.480, 0.496, 0.4]}, pose: [-1.984, -2.480]}
  - {shape: {box: [0.992, 0.496, 0.4]}, pose: [0.248, -2.480]}
  - {shape: {box: [0.992, 0.496, 0.4]}, pose: [1.736, -2.480]}
  - {shape: {box: [1.488, 0.496, 0.4]}, pose: [3.472, -2.480]}
  - {shape: {box: [0.992, 4.464, 0.4]}, pose: [-2.728, 0.000]}
  - {shape: {box: [0.496, 0.992, 0.4]}, pose: [0.496, -1.736]}
  - {shape: {box: [0.992, 0.992, 0.4]}, pose: [3.720, -1.736]}
  - {shape: {box: [0.496, 0.496, 0.4]}, pose: [-0.992, -1.488]}
  - {shape: {box: [0.496, 0.496, 0.4]}, pose: [1.984, -1.488]}
  - {shape: {box: [5.952, 0.496, 0.4]}, pose: [1.240, -0.992]}
  - {shape: {box: [0.992, 2.480, 0.4]}, pose: [-1.240, 0.496]}
  - {shape: {box: [0.992, 0.992, 0.4]}, pose: [3.720, -0.248]}
  - {shape: {box: [1.984, 0.496, 0.4]}, pose: [1.240, 0.000]}
  - {shape: {box: [2.480, 0.496, 0.4]}, pose: [0.992, 0.496]}
  - {shape: {box: [1.488, 1.984, 0.4]}, pose: [3.472, 1.240]}
  - {shape: {box: [0.496, 0.992, 0.4]}, pose: [1.984, 1.240]}
  - {shape: {box: [0.496, 0.496, 0.4]}, pose: [0.496, 1.488]}
  - {shape: {box: [2.480, 0.496, 0.4]}, pose: [-0.496, 1.984]}
  - {shape: {box: [0.992, 0.496, 0.4]}, pose: [1.736, 1.984]}
  - {shape: {box: [0.496, 0.992, 0.4]}, pose: [1.984, 2.728]}
  - {shape: {box: [0.992, 0.992, 0.4]}, pose: [3.720, 2.728]}
  - {shape: {box: [0.496, 0.496, 0.4]}, pose: [-2.480, 2.976]}
  - {shape: {box: [1.984, 0.496, 0.4]}, pose: [-0.248, 2.976]}
  - {shape: {box: [8.432, 0.992, 0.4]}, pose: [0.000, 3.720]}
