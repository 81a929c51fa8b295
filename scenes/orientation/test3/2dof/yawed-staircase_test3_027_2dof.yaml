# yawed-staircase_test3_027: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.550 rad is 3.028 rad from the start yaw 0.705 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 3000036: agent_radius=0.100 corridor=1.47 cell=0.294 shape=box object=0.194x0.194 corners=1 run=2 yaw=0.705 goal_yaw=-2.550 yaw_tolerance=0.200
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
name: yawed-staircase_test3_027_2dof
bounds: [-1.323, -1.323, 1.323, 1.323]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.882, -0.588]
object:
  shape: {box: [0.194, 0.194, 0.200]}
  start: [-0.588, -0.588, 0.705]
goal: {center: [0.588, 0.882], size: [0.176, 0.176], yaw: -2.550, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [0.000, -1.176]}
  - {shape: {box: [0.294, 0.588, 0.4]}, pose: [-1.176, -0.735]}
  - {shape: {box: [1.764, 0.294, 0.4]}, pose: [0.441, -0.882]}
  - {shape: {box: [0.588, 1.176, 0.4]}, pose: [1.029, -0.147]}
  - {shape: {box: [1.470, 0.294, 0.4]}, pose: [-0.588, -0.294]}
  - {shape: {box: [1.764, 1.176, 0.4]}, pose: [-0.441, 0.441]}
  - {shape: {box: [0.294, 0.588, 0.4]}, pose: [1.176, 0.735]}
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [0.000, 1.176]}
