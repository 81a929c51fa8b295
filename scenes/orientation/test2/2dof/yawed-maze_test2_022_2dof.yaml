# yawed-maze_test2_022: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.751 rad is 1.254 rad from the start yaw 1.497 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000043: agent_radius=0.250 corridor=1.18 cell=0.590 shape=box object=0.342x0.342 size=15 yaw=1.497 goal_yaw=2.751 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   ###############
#   ###############
#   #..#..#..#..###
#   #.....#.....###
#   #.########.####
#   #.##..####..###
#   #.##........###
#   #.##.##########
#   #.##..#..#..###
#   #.##.....#..###
#   #.#####.##.####
#   #..####..#..###
#   #...........###
#   ###############
name: yawed-maze_test2_022_2dof
bounds: [-4.425, -4.425, 4.425, 4.425]
robot: robots/disc_agent_r250.urdf
agent_start: [-2.950, 2.360]
object:
  shape: {box: [0.342, 0.342, 0.200]}
  start: [0.000, -1.770, 1.497]
goal: {center: [0.000, 1.770], size: [0.354, 0.354], yaw: 2.751, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.850, 0.590, 0.4]}, pose: [0.000, -4.130]}
  - {shape: {box: [0.590, 6.490, 0.4]}, pose: [-4.130, -0.590]}
  - {shape: {box: [1.770, 1.180, 0.4]}, pose: [3.540, -3.245]}
  - {shape: {box: [2.360, 0.590, 0.4]}, pose: [-1.475, -2.950]}
  - {shape: {box: [0.590, 0.590, 0.4]}, pose: [1.180, -2.950]}
  - {shape: {box: [2.950, 0.590, 0.4]}, pose: [-1.770, -2.360]}
  - {shape: {box: [1.180, 0.590, 0.4]}, pose: [0.885, -2.360]}
  - {shape: {box: [2.360, 0.590, 0.4]}, pose: [3.245, -2.360]}
  - {shape: {box: [1.180, 2.950, 0.4]}, pose: [-2.655, -0.590]}
  - {shape: {box: [0.590, 1.180, 0.4]}, pose: [1.180, -1.475]}
  - {shape: {box: [1.770, 1.180, 0.4]}, pose: [3.540, -1.475]}
  - {shape: {box: [0.590, 0.590, 0.4]}, pose: [-0.590, -1.180]}
  - {shape: {box: [5.900, 0.590, 0.4]}, pose: [1.475, -0.590]}
  - {shape: {box: [1.770, 1.180, 0.4]}, pose: [3.540, 0.295]}
  - {shape: {box: [2.360, 0.590, 0.4]}, pose: [0.295, 0.590]}
  - {shape: {box: [4.720, 0.590, 0.4]}, pose: [-0.885, 1.180]}
  - {shape: {box: [2.360, 0.590, 0.4]}, pose: [3.245, 1.180]}
  - {shape: {box: [0.590, 1.180, 0.4]}, pose: [-0.590, 2.065]}
  - {shape: {box: [1.770, 1.180, 0.4]}, pose: [3.540, 2.065]}
  - {shape: {box: [0.590, 0.590, 0.4]}, pose: [-2.360, 2.360]}
  - {shape: {box: [0.590, 0.590, 0.4]}, pose: [1.180, 2.360]}
  - {shape: {box: [8.850, 1.770, 0.4]}, pose: [0.000, 3.540]}
