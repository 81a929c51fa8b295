# yawed-maze_test3_008: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.031 rad is 0.841 rad from the start yaw 0.190 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000013: agent_radius=0.250 corridor=1.29 cell=0.645 shape=ell object=0.297x0.297 size=7 yaw=0.190 goal_yaw=1.031 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #######
#   #..#..#
#   #.....#
#   ####.##
#   #..#..#
#   #.....#
#   #######
name: yawed-maze_test3_008_2dof
bounds: [-2.258, -2.258, 2.258, 2.258]
robot: robots/disc_agent_r250.urdf
agent_start: [1.290, -0.645]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.495}}
  start: [-1.290, -1.290, 0.190]
goal: {center: [-1.290, 0.645], size: [0.387, 0.387], yaw: 1.031, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.515, 0.645, 0.4]}, pose: [0.000, -1.935]}
  - {shape: {box: [0.645, 1.290, 0.4]}, pose: [-1.935, -0.968]}
  - {shape: {box: [0.645, 1.290, 0.4]}, pose: [1.935, -0.968]}
  - {shape: {box: [0.645, 0.645, 0.4]}, pose: [0.000, -0.645]}
  - {shape: {box: [2.580, 0.645, 0.4]}, pose: [-0.968, 0.000]}
  - {shape: {box: [1.290, 0.645, 0.4]}, pose: [1.612, 0.000]}
  - {shape: {box: [0.645, 1.290, 0.4]}, pose: [-1.935, 0.967]}
  - {shape: {box: [0.645, 1.290, 0.4]}, pose: [1.935, 0.967]}
  - {shape: {box: [0.645, 0.645, 0.4]}, pose: [0.000, 1.290]}
  - {shape: {box: [4.515, 0.645, 0.4]}, pose: [0.000, 1.935]}
