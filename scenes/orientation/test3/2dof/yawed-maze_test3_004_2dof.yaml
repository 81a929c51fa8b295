# yawed-maze_test3_004: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.164 rad is 0.221 rad from the start yaw 1.385 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000005: agent_radius=0.140 corridor=1.39 cell=0.389 shape=ell object=0.183x0.183 size=9 yaw=1.385 goal_yaw=1.164 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #########
#   #########
#   #########
#   #..#..###
#   #.....###
#   ####.####
#   #..#..###
#   #.....###
#   #########
name: yawed-maze_test3_004_2dof
bounds: [-1.751, -1.751, 1.751, 1.751]
robot: robots/disc_agent_r140.urdf
agent_start: [0.000, -1.167]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.305}}
  start: [-1.167, 0.000, 1.385]
goal: {center: [-1.167, -1.167], size: [0.233, 0.233], yaw: 1.164, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.501, 0.389, 0.4]}, pose: [0.000, -1.556]}
  - {shape: {box: [0.389, 0.778, 0.4]}, pose: [-1.556, -0.973]}
  - {shape: {box: [1.167, 0.778, 0.4]}, pose: [1.167, -0.973]}
  - {shape: {box: [0.389, 0.389, 0.4]}, pose: [-0.389, -0.778]}
  - {shape: {box: [1.556, 0.389, 0.4]}, pose: [-0.973, -0.389]}
  - {shape: {box: [1.556, 0.389, 0.4]}, pose: [0.972, -0.389]}
  - {shape: {box: [0.389, 0.778, 0.4]}, pose: [-1.556, 0.194]}
  - {shape: {box: [1.167, 0.778, 0.4]}, pose: [1.167, 0.194]}
  - {shape: {box: [0.389, 0.389, 0.4]}, pose: [-0.389, 0.389]}
  - {shape: {box: [3.501, 1.167, 0.4]}, pose: [0.000, 1.167]}
