# yawed-serpentine_dev_004: orientation dev problem of `regrasp scenes --family yawed-serpentine --set dev` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.982 rad is 0.610 rad from the start yaw -2.372 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 7: agent_radius=0.190 corridor=1.36 cell=0.517 shape=box object=0.253x0.253 corners=8 run=3 yaw=-2.372 goal_yaw=-2.982 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #########
#   ######..#
#   #.......#
#   #..######
#   #.#######
#   #..######
#   #.......#
#   ######..#
#   #######.#
#   ######..#
#   #.......#
#   #..######
#   #.#######
#   #..######
#   #.......#
#   ######..#
#   #######.#
#   ######..#
#   #.......#
#   #..######
#   #########
name: yawed-serpentine_dev_004_2dof
bounds: [-2.327, -5.429, 2.327, 5.429]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.551, -4.136]
object:
  shape: {box: [0.253, 0.253, 0.200]}
  start: [-1.034, -4.136, -2.372]
goal: {center: [1.551, 4.136], size: [0.310, 0.310], yaw: -2.982, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.653, 0.517, 0.4]}, pose: [0.000, -5.170]}
  - {shape: {box: [0.517, 1.034, 0.4]}, pose: [-2.068, -4.395]}
  - {shape: {box: [3.102, 0.517, 0.4]}, pose: [0.776, -4.653]}
  - {shape: {box: [0.517, 2.585, 0.4]}, pose: [2.068, -3.102]}
  - {shape: {box: [3.102, 0.517, 0.4]}, pose: [-0.776, -3.619]}
  - {shape: {box: [3.619, 0.517, 0.4]}, pose: [-0.517, -3.102]}
  - {shape: {box: [3.102, 0.517, 0.4]}, pose: [-0.776, -2.585]}
  - {shape: {box: [0.517, 2.585, 0.4]}, pose: [-2.068, -1.034]}
  - {shape: {box: [3.102, 0.517, 0.4]}, pose: [0.776, -1.551]}
  - {shape: {box: [3.619, 0.517, 0.4]}, pose: [0.517, -1.034]}
  - {shape: {box: [3.102, 0.517, 0.4]}, pose: [0.776, -0.517]}
  - {shape: {box: [0.517, 2.585, 0.4]}, pose: [2.068, 1.034]}
  - {shape: {box: [3.102, 0.517, 0.4]}, pose: [-0.776, 0.517]}
  - {shape: {box: [3.619, 0.517, 0.4]}, pose: [-0.517, 1.034]}
  - {shape: {box: [3.102, 0.517, 0.4]}, pose: [-0.776, 1.551]}
  - {shape: {box: [0.517, 2.585, 0.4]}, pose: [-2.068, 3.102]}
  - {shape: {box: [3.102, 0.517, 0.4]}, pose: [0.776, 2.585]}
  - {shape: {box: [3.619, 0.517, 0.4]}, pose: [0.517, 3.102]}
  - {shape: {box: [3.102, 0.517, 0.4]}, pose: [0.776, 3.619]}
  - {shape: {box: [0.517, 1.034, 0.4]}, pose: [2.068, 4.394]}
  - {shape: {box: [3.102, 0.517, 0.4]}, pose: [-0.776, 4.653]}
  - {shape: {box: [4.653, 0.517, 0.4]}, pose: [0.000, 5.170]}
