# yawed-maze_test_013: orientation test problem of `regrasp scenes --family yawed-maze --set test` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.191 rad is 0.822 rad from the start yaw 3.013 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 1000023: agent_radius=0.210 corridor=1.47 cell=0.617 shape=box object=0.309x0.309 size=8 yaw=3.013 goal_yaw=2.191 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #.....##
#   ####.###
#   #..#..##
#   #.....##
#   ########
name: yawed-maze_test_013_2dof
bounds: [-2.468, -2.468, 2.468, 2.468]
robot: robots/disc_agent_r210.urdf
agent_start: [-0.308, 0.308]
object:
  shape: {box: [0.309, 0.309, 0.200]}
  start: [-1.542, 0.308, 3.013]
goal: {center: [-1.542, -1.542], size: [0.370, 0.370], yaw: 2.191, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.936, 0.617, 0.4]}, pose: [0.000, -2.159]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [-2.159, -1.234]}
  - {shape: {box: [1.234, 1.234, 0.4]}, pose: [1.851, -1.234]}
  - {shape: {box: [0.617, 0.617, 0.4]}, pose: [-0.308, -0.925]}
  - {shape: {box: [2.468, 0.617, 0.4]}, pose: [-1.234, -0.308]}
  - {shape: {box: [1.851, 0.617, 0.4]}, pose: [1.543, -0.308]}
  - {shape: {box: [0.617, 1.234, 0.4]}, pose: [-2.159, 0.617]}
  - {shape: {box: [1.234, 1.234, 0.4]}, pose: [1.851, 0.617]}
  - {shape: {box: [0.617, 0.617, 0.4]}, pose: [-0.308, 0.925]}
  - {shape: {box: [4.936, 1.234, 0.4]}, pose: [0.000, 1.851]}
