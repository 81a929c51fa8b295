# yawed-staircase_test3_004: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.514 rad is 1.998 rad from the start yaw 1.771 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 3000005: agent_radius=0.180 corridor=1.19 cell=0.428 shape=box object=0.257x0.257 corners=5 run=1 yaw=1.771 goal_yaw=-2.514 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ################
#   #############..#
#   #############..#
#   #############.##
#   ############..##
#   #########.....##
#   #########..#####
#   #########.######
#   ########..######
#   #####.....######
#   #####..#########
#   #####.##########
#   ####..##########
#   #.....##########
#   #..#############
#   ################
name: yawed-staircase_test3_004_2dof
bounds: [-3.424, -3.424, 3.424, 3.424]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.782, -2.354]
object:
  shape: {box: [0.257, 0.257, 0.200]}
  start: [-2.354, -2.354, 1.771]
goal: {center: [2.354, 2.782], size: [0.257, 0.257], yaw: -2.514, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.848, 0.428, 0.4]}, pose: [0.000, -3.210]}
  - {shape: {box: [0.428, 0.856, 0.4]}, pose: [-3.210, -2.568]}
  - {shape: {box: [5.564, 0.428, 0.4]}, pose: [0.642, -2.782]}
  - {shape: {box: [4.280, 1.284, 0.4]}, pose: [1.284, -1.926]}
  - {shape: {box: [1.712, 0.428, 0.4]}, pose: [-2.568, -1.926]}
  - {shape: {box: [2.140, 1.284, 0.4]}, pose: [-2.354, -1.070]}
  - {shape: {box: [3.852, 0.428, 0.4]}, pose: [1.498, -1.070]}
  - {shape: {box: [2.568, 1.284, 0.4]}, pose: [2.140, -0.214]}
  - {shape: {box: [3.424, 0.428, 0.4]}, pose: [-1.712, -0.214]}
  - {shape: {box: [3.852, 1.284, 0.4]}, pose: [-1.498, 0.642]}
  - {shape: {box: [2.140, 0.428, 0.4]}, pose: [2.354, 0.642]}
  - {shape: {box: [0.856, 1.284, 0.4]}, pose: [2.996, 1.498]}
  - {shape: {box: [5.136, 0.428, 0.4]}, pose: [-0.856, 1.498]}
  - {shape: {box: [5.564, 1.284, 0.4]}, pose: [-0.642, 2.354]}
  - {shape: {box: [0.428, 0.856, 0.4]}, pose: [3.210, 2.568]}
  - {shape: {box: [6.848, 0.428, 0.4]}, pose: [0.000, 3.210]}
