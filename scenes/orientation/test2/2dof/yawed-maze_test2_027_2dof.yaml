# yawed-maze_test2_027: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.385 rad is 0.816 rad from the start yaw 1.201 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000056: agent_radius=0.150 corridor=1.39 cell=0.417 shape=box object=0.234x0.234 size=8 yaw=1.201 goal_yaw=0.385 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #.....##
#   #.##.###
#   #..#..##
#   #..#..##
#   ########
name: yawed-maze_test2_027_2dof
bounds: [-1.668, -1.668, 1.668, 1.668]
robot: robots/disc_agent_r150.urdf
agent_start: [0.208, -0.208]
object:
  shape: {box: [0.234, 0.234, 0.200]}
  start: [0.208, -1.042, 1.201]
goal: {center: [-1.042, -1.042], size: [0.250, 0.250], yaw: 0.385, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.336, 0.417, 0.4]}, pose: [0.000, -1.460]}
  - {shape: {box: [0.417, 2.085, 0.4]}, pose: [-1.460, -0.208]}
  - {shape: {box: [0.417, 0.834, 0.4]}, pose: [-0.208, -0.834]}
  - {shape: {box: [0.834, 0.834, 0.4]}, pose: [1.251, -0.834]}
  - {shape: {box: [0.834, 0.417, 0.4]}, pose: [-0.417, -0.208]}
  - {shape: {box: [1.251, 0.417, 0.4]}, pose: [1.042, -0.208]}
  - {shape: {box: [0.834, 0.834, 0.4]}, pose: [1.251, 0.417]}
  - {shape: {box: [0.417, 0.417, 0.4]}, pose: [-0.208, 0.625]}
  - {shape: {box: [3.336, 0.834, 0.4]}, pose: [0.000, 1.251]}
