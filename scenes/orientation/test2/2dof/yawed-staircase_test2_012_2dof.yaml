# yawed-staircase_test2_012: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.799 rad is 2.700 rad from the start yaw 1.784 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000017: agent_radius=0.200 corridor=1.50 cell=0.600 shape=stick aspect=5 object=0.058x0.288 corners=4 run=2 yaw=1.784 goal_yaw=-1.799 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##################
#   ###############..#
#   ###########......#
#   ###########..#####
#   ###########.######
#   ###########.######
#   ##########..######
#   ######......######
#   ######..##########
#   ######.###########
#   ######.###########
#   #####..###########
#   #......###########
#   #..###############
#   ##################
name: yawed-staircase_test2_012_2dof
bounds: [-5.400, -4.500, 5.400, 4.500]
robot: robots/disc_agent_r200.urdf
agent_start: [-4.500, -3.600]
object:
  shape: {box: [0.058, 0.288, 0.200]}
  start: [-3.900, -3.000, 1.784]
goal: {center: [4.500, 3.000], size: [0.360, 0.360], yaw: -1.799, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [10.800, 0.600, 0.4]}, pose: [0.000, -4.200]}
  - {shape: {box: [0.600, 1.200, 0.4]}, pose: [-5.100, -3.300]}
  - {shape: {box: [9.000, 0.600, 0.4]}, pose: [0.900, -3.600]}
  - {shape: {box: [6.600, 2.400, 0.4]}, pose: [2.100, -2.100]}
  - {shape: {box: [3.000, 0.600, 0.4]}, pose: [-3.900, -2.400]}
  - {shape: {box: [3.600, 2.400, 0.4]}, pose: [-3.600, -0.900]}
  - {shape: {box: [6.000, 0.600, 0.4]}, pose: [2.400, -0.600]}
  - {shape: {box: [3.600, 2.400, 0.4]}, pose: [3.600, 0.900]}
  - {shape: {box: [6.000, 0.600, 0.4]}, pose: [-2.400, 0.600]}
  - {shape: {box: [6.600, 2.400, 0.4]}, pose: [-2.100, 2.100]}
  - {shape: {box: [3.000, 0.600, 0.4]}, pose: [3.900, 2.400]}
  - {shape: {box: [0.600, 1.200, 0.4]}, pose: [5.100, 3.300]}
  - {shape: {box: [9.000, 0.600, 0.4]}, pose: [-0.900, 3.600]}
  - {shape: {box: [10.800, 0.600, 0.4]}, pose: [0.000, 4.200]}
