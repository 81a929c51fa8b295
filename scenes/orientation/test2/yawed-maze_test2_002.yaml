# yawed-maze_test2_002: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.00, 199 yaw step(s) of 2.5 deg (grid 0.020 m, 284408 nodes expanded)
# needs a turn: the goal yaw -0.648 rad is 0.288 rad from the start yaw -0.360 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000002: agent_radius=0.110 corridor=1.49 cell=0.328 shape=box object=0.213x0.213 size=14 yaw=-0.360 goal_yaw=-0.648 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   ##############
#   #..#..#..#..##
#   #..#........##
#   #.#####.######
#   #..#..#..#..##
#   #.....#.....##
#   ####.##.##.###
#   #..#..#..#.###
#   #.....#..#.###
#   #.########.###
#   #..#######..##
#   #...........##
#   ##############
name: yawed-maze_test2_002
bounds: [-2.296, -2.296, 2.296, 2.296]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [1.476, 0.164]
object:
  shape: {box: [0.213, 0.213, 0.200]}
  start: [-1.804, 0.164, -0.360]
goal: {center: [0.164, 1.148], size: [0.197, 0.197], yaw: -0.648, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.592, 0.328, 0.4]}, pose: [0.000, -2.132]}
  - {shape: {box: [0.328, 1.640, 0.4]}, pose: [-2.132, -1.148]}
  - {shape: {box: [0.656, 0.656, 0.4]}, pose: [1.968, -1.640]}
  - {shape: {box: [2.296, 0.328, 0.4]}, pose: [-0.164, -1.476]}
  - {shape: {box: [2.624, 0.328, 0.4]}, pose: [-0.328, -1.148]}
  - {shape: {box: [0.984, 1.312, 0.4]}, pose: [1.804, -0.656]}
  - {shape: {box: [0.328, 0.656, 0.4]}, pose: [-0.164, -0.656]}
  - {shape: {box: [0.328, 0.656, 0.4]}, pose: [0.820, -0.656]}
  - {shape: {box: [0.328, 0.328, 0.4]}, pose: [-1.148, -0.492]}
  - {shape: {box: [1.312, 0.328, 0.4]}, pose: [-1.640, -0.164]}
  - {shape: {box: [0.656, 0.328, 0.4]}, pose: [-0.328, -0.164]}
  - {shape: {box: [0.656, 0.328, 0.4]}, pose: [0.656, -0.164]}
  - {shape: {box: [0.328, 1.640, 0.4]}, pose: [-2.132, 0.820]}
  - {shape: {box: [0.328, 0.656, 0.4]}, pose: [-0.164, 0.328]}
  - {shape: {box: [0.656, 0.656, 0.4]}, pose: [1.968, 0.328]}
  - {shape: {box: [0.328, 0.328, 0.4]}, pose: [-1.148, 0.492]}
  - {shape: {box: [0.328, 0.328, 0.4]}, pose: [0.820, 0.492]}
  - {shape: {box: [1.640, 0.328, 0.4]}, pose: [-0.820, 0.820]}
  - {shape: {box: [1.968, 0.328, 0.4]}, pose: [1.312, 0.820]}
  - {shape: {box: [0.328, 0.656, 0.4]}, pose: [-1.148, 1.312]}
  - {shape: {box: [0.656, 0.656, 0.4]}, pose: [1.968, 1.312]}
  - {shape: {box: [0.328, 0.328, 0.4]}, pose: [-0.164, 1.476]}
  - {shape: {box: [0.328, 0.328, 0.4]}, pose: [0.820, 1.476]}
  - {shape: {box: [4.592, 0.656, 0.4]}, pose: [0.000, 1.968]}
