# yawed-staircase_test2_028: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.099 rad is 0.728 rad from the start yaw -2.827 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000038: agent_radius=0.110 corridor=1.37 cell=0.301 shape=stick aspect=5 object=0.157x0.031 corners=1 run=1 yaw=-2.827 goal_yaw=-2.099 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########
#   #####..#
#   #####..#
#   #####.##
#   ####..##
#   #.....##
#   #..#####
#   ########
name: yawed-staircase_test2_028_2dof
bounds: [-1.204, -1.204, 1.204, 1.204]
robot: robots/disc_agent_r110.urdf
agent_start: [-0.452, -0.752]
object:
  shape: {box: [0.157, 0.031, 0.200]}
  start: [-0.452, -0.452, -2.827]
goal: {center: [0.452, 0.752], size: [0.181, 0.181], yaw: -2.099, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [2.408, 0.301, 0.4]}, pose: [0.000, -1.053]}
  - {shape: {box: [0.301, 0.602, 0.4]}, pose: [-1.053, -0.602]}
  - {shape: {box: [1.505, 0.301, 0.4]}, pose: [0.452, -0.752]}
  - {shape: {box: [0.602, 0.903, 0.4]}, pose: [0.903, -0.151]}
  - {shape: {box: [1.204, 0.301, 0.4]}, pose: [-0.602, -0.151]}
  - {shape: {box: [1.505, 0.903, 0.4]}, pose: [-0.452, 0.452]}
  - {shape: {box: [0.301, 0.602, 0.4]}, pose: [1.053, 0.602]}
  - {shape: {box: [2.408, 0.301, 0.4]}, pose: [0.000, 1.053]}
