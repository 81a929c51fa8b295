# yawed-staircase_test2_006: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.697 rad is 1.047 rad from the start yaw -1.744 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000009: agent_radius=0.140 corridor=1.35 cell=0.378 shape=stick aspect=3 object=0.200x0.067 corners=5 run=1 yaw=-1.744 goal_yaw=-0.697 yaw_tolerance=0.200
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
name: yawed-staircase_test2_006_2dof
bounds: [-3.024, -3.024, 3.024, 3.024]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.457, -2.457]
object:
  shape: {box: [0.200, 0.067, 0.200]}
  start: [-2.079, -2.079, -1.744]
goal: {center: [2.079, 2.457], size: [0.227, 0.227], yaw: -0.697, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.048, 0.378, 0.4]}, pose: [0.000, -2.835]}
  - {shape: {box: [0.378, 0.756, 0.4]}, pose: [-2.835, -2.268]}
  - {shape: {box: [4.914, 0.378, 0.4]}, pose: [0.567, -2.457]}
  - {shape: {box: [3.780, 1.134, 0.4]}, pose: [1.134, -1.701]}
  - {shape: {box: [1.512, 0.378, 0.4]}, pose: [-2.268, -1.701]}
  - {shape: {box: [1.890, 1.134, 0.4]}, pose: [-2.079, -0.945]}
  - {shape: {box: [3.402, 0.378, 0.4]}, pose: [1.323, -0.945]}
  - {shape: {box: [2.268, 1.134, 0.4]}, pose: [1.890, -0.189]}
  - {shape: {box: [3.024, 0.378, 0.4]}, pose: [-1.512, -0.189]}
  - {shape: {box: [3.402, 1.134, 0.4]}, pose: [-1.323, 0.567]}
  - {shape: {box: [1.890, 0.378, 0.4]}, pose: [2.079, 0.567]}
  - {shape: {box: [0.756, 1.134, 0.4]}, pose: [2.646, 1.323]}
  - {shape: {box: [4.536, 0.378, 0.4]}, pose: [-0.756, 1.323]}
  - {shape: {box: [4.914, 1.134, 0.4]}, pose: [-0.567, 2.079]}
  - {shape: {box: [0.378, 0.756, 0.4]}, pose: [2.835, 2.268]}
  - {shape: {box: [6.048, 0.378, 0.4]}, pose: [0.000, 2.835]}
