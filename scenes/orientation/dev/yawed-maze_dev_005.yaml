# yawed-maze_dev_005: orientation dev problem of `regrasp scenes --family yawed-maze --set dev` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 238394 nodes expanded)
# needs a turn: the goal yaw -1.611 rad is 0.995 rad from the start yaw -2.606 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 9: agent_radius=0.140 corridor=1.21 cell=0.339 shape=ell object=0.149x0.149 size=18 yaw=-2.606 goal_yaw=-1.611 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##################
#   ##################
#   ##################
#   #..#..#..####..###
#   #.....#........###
#   #.##.##.##########
#   #.##..#..#..#..###
#   #.##.....#.....###
#   #.########.##.####
#   #.##..####..#.####
#   #.##........#.####
#   #.###########.####
#   #.##..####..#.####
#   #.##........#.####
#   #.##.#####.##.####
#   #..#..#..#..#..###
#   #........#.....###
#   ##################
name: yawed-maze_dev_005
bounds: [-3.051, -3.051, 3.051, 3.051]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-1.187, 1.526]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.248333}}
  start: [-1.526, 0.509, -2.606]
goal: {center: [-2.542, -1.526], size: [0.203, 0.203], yaw: -1.611, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.102, 0.339, 0.4]}, pose: [0.000, -2.881]}
  - {shape: {box: [0.339, 4.746, 0.4]}, pose: [-2.881, -0.339]}
  - {shape: {box: [0.339, 0.678, 0.4]}, pose: [0.170, -2.373]}
  - {shape: {box: [1.017, 0.678, 0.4]}, pose: [2.543, -2.373]}
  - {shape: {box: [0.339, 0.339, 0.4]}, pose: [-1.865, -2.204]}
  - {shape: {box: [0.339, 0.339, 0.4]}, pose: [-0.848, -2.204]}
  - {shape: {box: [0.339, 0.339, 0.4]}, pose: [1.187, -2.204]}
  - {shape: {box: [0.678, 1.017, 0.4]}, pose: [-2.034, -1.526]}
  - {shape: {box: [1.695, 0.339, 0.4]}, pose: [-0.509, -1.865]}
  - {shape: {box: [0.678, 0.339, 0.4]}, pose: [1.017, -1.865]}
  - {shape: {box: [1.356, 2.373, 0.4]}, pose: [2.373, -0.848]}
  - {shape: {box: [0.339, 0.678, 0.4]}, pose: [1.187, -1.356]}
  - {shape: {box: [1.356, 0.339, 0.4]}, pose: [-0.339, -1.187]}
  - {shape: {box: [3.729, 0.339, 0.4]}, pose: [-0.509, -0.848]}
  - {shape: {box: [0.678, 0.678, 0.4]}, pose: [-2.034, -0.339]}
  - {shape: {box: [0.339, 0.678, 0.4]}, pose: [1.187, -0.339]}
  - {shape: {box: [1.356, 0.339, 0.4]}, pose: [-0.339, -0.169]}
  - {shape: {box: [2.712, 0.339, 0.4]}, pose: [-1.017, 0.170]}
  - {shape: {box: [0.678, 0.339, 0.4]}, pose: [1.017, 0.170]}
  - {shape: {box: [0.678, 1.017, 0.4]}, pose: [-2.034, 0.848]}
  - {shape: {box: [0.339, 0.678, 0.4]}, pose: [0.170, 0.678]}
  - {shape: {box: [1.017, 0.678, 0.4]}, pose: [2.543, 0.678]}
  - {shape: {box: [0.339, 0.339, 0.4]}, pose: [-0.848, 0.848]}
  - {shape: {box: [0.339, 0.339, 0.4]}, pose: [1.187, 0.848]}
  - {shape: {box: [0.678, 0.339, 0.4]}, pose: [-1.017, 1.187]}
  - {shape: {box: [3.390, 0.339, 0.4]}, pose: [1.356, 1.187]}
  - {shape: {box: [0.339, 0.678, 0.4]}, pose: [-0.848, 1.695]}
  - {shape: {box: [1.017, 0.678, 0.4]}, pose: [2.543, 1.695]}
  - {shape: {box: [0.339, 0.339, 0.4]}, pose: [-1.865, 1.865]}
  - {shape: {box: [1.356, 0.339, 0.4]}, pose: [0.678, 1.865]}
  - {shape: {box: [6.102, 1.017, 0.4]}, pose: [0.000, 2.543]}
