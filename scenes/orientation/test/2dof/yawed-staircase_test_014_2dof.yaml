# yawed-staircase_test_014: orientation test problem of `regrasp scenes --family yawed-staircase --set test` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.727 rad is 0.791 rad from the start yaw -0.064 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 1000018: agent_radius=0.100 corridor=1.39 cell=0.278 shape=cylinder object=0.114x0.114 corners=1 run=1 yaw=-0.064 goal_yaw=0.727 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########
#   #####..#
#   #####..#
#   #####.##
#   ####..##
#   #.....##
#   #..#####
#   ########
name: yawed-staircase_test_014_2dof
bounds: [-1.112, -1.112, 1.112, 1.112]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.695, -0.695]
object:
  shape: {cylinder: [0.057, 0.200]}
  start: [-0.417, -0.417, -0.064]
goal: {center: [0.417, 0.695], size: [0.167, 0.167], yaw: 0.727, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [2.224, 0.278, 0.4]}, pose: [0.000, -0.973]}
  - {shape: {box: [0.278, 0.556, 0.4]}, pose: [-0.973, -0.556]}
  - {shape: {box: [1.390, 0.278, 0.4]}, pose: [0.417, -0.695]}
  - {shape: {box: [0.556, 0.834, 0.4]}, pose: [0.834, -0.139]}
  - {shape: {box: [1.112, 0.278, 0.4]}, pose: [-0.556, -0.139]}
  - {shape: {box: [1.390, 0.834, 0.4]}, pose: [-0.417, 0.417]}
  - {shape: {box: [0.278, 0.556, 0.4]}, pose: [0.973, 0.556]}
  - {shape: {box: [2.224, 0.278, 0.4]}, pose: [0.000, 0.973]}
