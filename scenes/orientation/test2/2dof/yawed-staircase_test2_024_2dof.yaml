# yawed-staircase_test2_024: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.536 rad is 0.944 rad from the start yaw -2.480 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000032: agent_radius=0.140 corridor=1.20 cell=0.336 shape=cylinder object=0.148x0.148 corners=3 run=3 yaw=-2.480 goal_yaw=-1.536 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ################
#   #############..#
#   #############..#
#   #############.##
#   #############.##
#   #############.##
#   ############..##
#   #######.......##
#   #######..#######
#   #######.########
#   #######.########
#   #######.########
#   ######..########
#   #.......########
#   #..#############
#   ################
name: yawed-staircase_test2_024_2dof
bounds: [-2.688, -2.688, 2.688, 2.688]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.848, -2.184]
object:
  shape: {cylinder: [0.074, 0.200]}
  start: [-1.848, -1.848, -2.480]
goal: {center: [1.848, 2.184], size: [0.202, 0.202], yaw: -1.536, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.376, 0.336, 0.4]}, pose: [0.000, -2.520]}
  - {shape: {box: [0.336, 0.672, 0.4]}, pose: [-2.520, -2.016]}
  - {shape: {box: [4.368, 0.336, 0.4]}, pose: [0.504, -2.184]}
  - {shape: {box: [2.688, 1.680, 0.4]}, pose: [1.344, -1.176]}
  - {shape: {box: [2.016, 0.336, 0.4]}, pose: [-1.680, -1.512]}
  - {shape: {box: [2.352, 1.680, 0.4]}, pose: [-1.512, -0.504]}
  - {shape: {box: [2.352, 0.336, 0.4]}, pose: [1.512, -0.168]}
  - {shape: {box: [0.672, 1.680, 0.4]}, pose: [2.352, 0.840]}
  - {shape: {box: [4.032, 0.336, 0.4]}, pose: [-0.672, 0.504]}
  - {shape: {box: [4.368, 1.680, 0.4]}, pose: [-0.504, 1.512]}
  - {shape: {box: [0.336, 0.672, 0.4]}, pose: [2.520, 2.016]}
  - {shape: {box: [5.376, 0.336, 0.4]}, pose: [0.000, 2.520]}
