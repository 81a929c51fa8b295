# yawed-maze_test3_022: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.169 rad is 2.745 rad from the start yaw 1.576 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000038: agent_radius=0.220 corridor=1.46 cell=0.642 shape=cylinder object=0.424x0.424 size=12 yaw=1.576 goal_yaw=-1.169 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..#..#..###
#   #........###
#   ####.#######
#   #..#..#..###
#   #.....#..###
#   #.#####.####
#   #..####..###
#   #........###
#   ############
name: yawed-maze_test3_022_2dof
bounds: [-3.852, -3.852, 3.852, 3.852]
robot: robots/disc_agent_r220.urdf
agent_start: [0.963, 1.605]
object:
  shape: {cylinder: [0.212, 0.200]}
  start: [0.963, 0.963, 1.576]
goal: {center: [-2.889, -0.963], size: [0.385, 0.385], yaw: -1.169, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.704, 0.642, 0.4]}, pose: [0.000, -3.531]}
  - {shape: {box: [0.642, 3.210, 0.4]}, pose: [-3.531, -1.605]}
  - {shape: {box: [1.926, 1.284, 0.4]}, pose: [2.889, -2.568]}
  - {shape: {box: [2.568, 0.642, 0.4]}, pose: [-0.642, -2.247]}
  - {shape: {box: [3.210, 0.642, 0.4]}, pose: [-0.963, -1.605]}
  - {shape: {box: [2.568, 0.642, 0.4]}, pose: [2.568, -1.605]}
  - {shape: {box: [0.642, 1.284, 0.4]}, pose: [0.321, -0.642]}
  - {shape: {box: [1.926, 1.284, 0.4]}, pose: [2.889, -0.642]}
  - {shape: {box: [0.642, 0.642, 0.4]}, pose: [-1.605, -0.321]}
  - {shape: {box: [2.568, 0.642, 0.4]}, pose: [-2.568, 0.321]}
  - {shape: {box: [4.494, 0.642, 0.4]}, pose: [1.605, 0.321]}
  - {shape: {box: [0.642, 1.284, 0.4]}, pose: [-3.531, 1.284]}
  - {shape: {box: [1.926, 1.284, 0.4]}, pose: [2.889, 1.284]}
  - {shape: {box: [0.642, 0.642, 0.4]}, pose: [-1.605, 1.605]}
  - {shape: {box: [0.642, 0.642, 0.4]}, pose: [0.321, 1.605]}
  - {shape: {box: [7.704, 1.926, 0.4]}, pose: [0.000, 2.889]}
