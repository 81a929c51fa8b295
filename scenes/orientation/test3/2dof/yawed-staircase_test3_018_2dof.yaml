# yawed-staircase_test3_018: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.589 rad is 1.846 rad from the start yaw -0.257 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 3000026: agent_radius=0.130 corridor=1.32 cell=0.343 shape=box object=0.206x0.206 corners=1 run=2 yaw=-0.257 goal_yaw=1.589 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #########
#   ######..#
#   ######..#
#   ######.##
#   ######.##
#   #####..##
#   #......##
#   #..######
#   #########
name: yawed-staircase_test3_018_2dof
bounds: [-1.544, -1.544, 1.544, 1.544]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.029, -1.029]
object:
  shape: {box: [0.206, 0.206, 0.200]}
  start: [-0.686, -0.686, -0.257]
goal: {center: [0.686, 1.029], size: [0.206, 0.206], yaw: 1.589, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.087, 0.343, 0.4]}, pose: [0.000, -1.372]}
  - {shape: {box: [0.343, 0.686, 0.4]}, pose: [-1.372, -0.858]}
  - {shape: {box: [2.058, 0.343, 0.4]}, pose: [0.515, -1.029]}
  - {shape: {box: [0.686, 1.372, 0.4]}, pose: [1.201, -0.171]}
  - {shape: {box: [1.715, 0.343, 0.4]}, pose: [-0.686, -0.343]}
  - {shape: {box: [2.058, 1.372, 0.4]}, pose: [-0.514, 0.515]}
  - {shape: {box: [0.343, 0.686, 0.4]}, pose: [1.372, 0.858]}
  - {shape: {box: [3.087, 0.343, 0.4]}, pose: [0.000, 1.372]}
