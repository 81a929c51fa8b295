# yawed-staircase_test_007: orientation test problem of `regrasp scenes --family yawed-staircase --set test` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.943 rad is 2.512 rad from the start yaw -2.828 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 1000008: agent_radius=0.140 corridor=1.44 cell=0.403 shape=stick aspect=2 object=0.093x0.185 corners=5 run=1 yaw=-2.828 goal_yaw=0.943 yaw_tolerance=0.200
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
name: yawed-staircase_test_007_2dof
bounds: [-3.224, -3.224, 3.224, 3.224]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.620, -2.620]
object:
  shape: {box: [0.093, 0.185, 0.200]}
  start: [-2.216, -2.216, -2.828]
goal: {center: [2.216, 2.620], size: [0.242, 0.242], yaw: 0.943, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.448, 0.403, 0.4]}, pose: [0.000, -3.022]}
  - {shape: {box: [0.403, 0.806, 0.4]}, pose: [-3.022, -2.418]}
  - {shape: {box: [5.239, 0.403, 0.4]}, pose: [0.604, -2.620]}
  - {shape: {box: [4.030, 1.209, 0.4]}, pose: [1.209, -1.814]}
  - {shape: {box: [1.612, 0.403, 0.4]}, pose: [-2.418, -1.814]}
  - {shape: {box: [2.015, 1.209, 0.4]}, pose: [-2.216, -1.008]}
  - {shape: {box: [3.627, 0.403, 0.4]}, pose: [1.410, -1.008]}
  - {shape: {box: [2.418, 1.209, 0.4]}, pose: [2.015, -0.202]}
  - {shape: {box: [3.224, 0.403, 0.4]}, pose: [-1.612, -0.202]}
  - {shape: {box: [3.627, 1.209, 0.4]}, pose: [-1.411, 0.604]}
  - {shape: {box: [2.015, 0.403, 0.4]}, pose: [2.216, 0.604]}
  - {shape: {box: [0.806, 1.209, 0.4]}, pose: [2.821, 1.410]}
  - {shape: {box: [4.836, 0.403, 0.4]}, pose: [-0.806, 1.410]}
  - {shape: {box: [5.239, 1.209, 0.4]}, pose: [-0.604, 2.216]}
  - {shape: {box: [0.403, 0.806, 0.4]}, pose: [3.022, 2.418]}
  - {shape: {box: [6.448, 0.403, 0.4]}, pose: [0.000, 3.022]}
