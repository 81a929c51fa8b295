# yawed-staircase_test_001: orientation test problem of `regrasp scenes --family yawed-staircase --set test` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.424 rad is 2.352 rad from the start yaw -2.776 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 1000001: agent_radius=0.150 corridor=1.21 cell=0.363 shape=box object=0.189x0.189 corners=7 run=1 yaw=-2.776 goal_yaw=-0.424 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ####################
#   #################..#
#   #################..#
#   #################.##
#   ################..##
#   #############.....##
#   #############..#####
#   #############.######
#   ############..######
#   #########.....######
#   #########..#########
#   #########.##########
#   ########..##########
#   #####.....##########
#   #####..#############
#   #####.##############
#   ####..##############
#   #.....##############
#   #..#################
#   ####################
name: yawed-staircase_test_001_2dof
bounds: [-3.630, -3.630, 3.630, 3.630]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.723, -3.085]
object:
  shape: {box: [0.189, 0.189, 0.200]}
  start: [-2.723, -2.723, -2.776]
goal: {center: [2.723, 3.085], size: [0.218, 0.218], yaw: -0.424, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.260, 0.363, 0.4]}, pose: [0.000, -3.449]}
  - {shape: {box: [0.363, 0.726, 0.4]}, pose: [-3.449, -2.904]}
  - {shape: {box: [6.171, 0.363, 0.4]}, pose: [0.545, -3.085]}
  - {shape: {box: [5.082, 1.089, 0.4]}, pose: [1.089, -2.359]}
  - {shape: {box: [1.452, 0.363, 0.4]}, pose: [-2.904, -2.359]}
  - {shape: {box: [1.815, 1.089, 0.4]}, pose: [-2.723, -1.633]}
  - {shape: {box: [4.719, 0.363, 0.4]}, pose: [1.271, -1.633]}
  - {shape: {box: [3.630, 1.089, 0.4]}, pose: [1.815, -0.907]}
  - {shape: {box: [2.904, 0.363, 0.4]}, pose: [-2.178, -0.907]}
  - {shape: {box: [3.267, 1.089, 0.4]}, pose: [-1.996, -0.181]}
  - {shape: {box: [3.267, 0.363, 0.4]}, pose: [1.997, -0.181]}
  - {shape: {box: [2.178, 1.089, 0.4]}, pose: [2.541, 0.545]}
  - {shape: {box: [4.356, 0.363, 0.4]}, pose: [-1.452, 0.545]}
  - {shape: {box: [4.719, 1.089, 0.4]}, pose: [-1.271, 1.271]}
  - {shape: {box: [1.815, 0.363, 0.4]}, pose: [2.723, 1.271]}
  - {shape: {box: [0.726, 1.089, 0.4]}, pose: [3.267, 1.997]}
  - {shape: {box: [5.808, 0.363, 0.4]}, pose: [-0.726, 1.997]}
  - {shape: {box: [6.171, 1.089, 0.4]}, pose: [-0.545, 2.723]}
  - {shape: {box: [0.363, 0.726, 0.4]}, pose: [3.449, 2.904]}
  - {shape: {box: [7.260, 0.363, 0.4]}, pose: [0.000, 3.449]}
