# yawed-maze_test_015: orientation test problem of `regrasp scenes --family yawed-maze --set test` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.379 rad is 2.074 rad from the start yaw 1.695 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 1000031: agent_radius=0.110 corridor=1.37 cell=0.301 shape=cylinder object=0.123x0.123 size=15 yaw=1.695 goal_yaw=-0.379 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   ###############
#   ###############
#   #..####..#..###
#   #...........###
#   #.#####.#######
#   #..#..#..#..###
#   #.....#.....###
#   ##########.####
#   #..#..#..#..###
#   #.....#.....###
#   #.##.##.##.####
#   #..#..#..#..###
#   #..#.....#..###
#   ###############
name: yawed-maze_test_015_2dof
bounds: [-2.257, -2.257, 2.257, 2.257]
robot: robots/disc_agent_r110.urdf
agent_start: [-0.602, 0.301]
object:
  shape: {cylinder: [0.061, 0.200]}
  start: [0.903, -0.903, 1.695]
goal: {center: [-1.806, 0.000], size: [0.181, 0.181], yaw: -0.379, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.515, 0.301, 0.4]}, pose: [0.000, -2.107]}
  - {shape: {box: [0.301, 1.505, 0.4]}, pose: [-2.107, -1.204]}
  - {shape: {box: [0.301, 0.602, 0.4]}, pose: [-1.204, -1.655]}
  - {shape: {box: [0.301, 0.602, 0.4]}, pose: [0.602, -1.655]}
  - {shape: {box: [0.903, 0.602, 0.4]}, pose: [1.806, -1.655]}
  - {shape: {box: [0.301, 0.301, 0.4]}, pose: [-0.301, -1.505]}
  - {shape: {box: [0.602, 0.301, 0.4]}, pose: [-1.354, -1.204]}
  - {shape: {box: [0.602, 0.301, 0.4]}, pose: [-0.451, -1.204]}
  - {shape: {box: [0.602, 0.301, 0.4]}, pose: [0.452, -1.204]}
  - {shape: {box: [1.204, 0.301, 0.4]}, pose: [1.655, -1.204]}
  - {shape: {box: [0.301, 0.602, 0.4]}, pose: [-0.301, -0.752]}
  - {shape: {box: [0.903, 0.602, 0.4]}, pose: [1.806, -0.752]}
  - {shape: {box: [0.301, 0.301, 0.4]}, pose: [-1.204, -0.602]}
  - {shape: {box: [0.301, 0.301, 0.4]}, pose: [0.602, -0.602]}
  - {shape: {box: [3.010, 0.301, 0.4]}, pose: [-0.752, -0.301]}
  - {shape: {box: [1.204, 0.301, 0.4]}, pose: [1.655, -0.301]}
  - {shape: {box: [0.301, 1.505, 0.4]}, pose: [-2.107, 0.602]}
  - {shape: {box: [0.301, 0.602, 0.4]}, pose: [-0.301, 0.151]}
  - {shape: {box: [0.903, 0.602, 0.4]}, pose: [1.806, 0.151]}
  - {shape: {box: [0.301, 0.301, 0.4]}, pose: [-1.204, 0.301]}
  - {shape: {box: [0.301, 0.301, 0.4]}, pose: [0.602, 0.301]}
  - {shape: {box: [1.505, 0.301, 0.4]}, pose: [-0.903, 0.602]}
  - {shape: {box: [2.107, 0.301, 0.4]}, pose: [1.204, 0.602]}
  - {shape: {box: [0.903, 0.602, 0.4]}, pose: [1.806, 1.054]}
  - {shape: {box: [1.204, 0.301, 0.4]}, pose: [-0.752, 1.204]}
  - {shape: {box: [0.301, 0.301, 0.4]}, pose: [0.602, 1.204]}
  - {shape: {box: [4.515, 0.903, 0.4]}, pose: [0.000, 1.806]}
