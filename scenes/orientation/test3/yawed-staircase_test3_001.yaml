# yawed-staircase_test3_001: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.25, 61 yaw step(s) of 2.5 deg (grid 0.020 m, 3265433 nodes expanded)
# needs a turn: the goal yaw -2.039 rad is 2.861 rad from the start yaw 1.383 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 3000001: agent_radius=0.220 corridor=1.23 cell=0.541 shape=stick aspect=5 object=0.044x0.222 corners=9 run=1 yaw=1.383 goal_yaw=-2.039 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########################
#   #####################..#
#   #####################..#
#   #####################.##
#   ####################..##
#   #################.....##
#   #################..#####
#   #################.######
#   ################..######
#   #############.....######
#   #############..#########
#   #############.##########
#   ############..##########
#   #########.....##########
#   #########..#############
#   #########.##############
#   ########..##############
#   #####.....##############
#   #####..#################
#   #####.##################
#   ####..##################
#   #.....##################
#   #..#####################
#   ########################
name: yawed-staircase_test3_001
bounds: [-6.492, -6.492, 6.492, 6.492]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-5.681, -5.140]
object:
  shape: {box: [0.044, 0.222, 0.200]}
  start: [-5.140, -5.140, 1.383]
goal: {center: [5.139, 5.681], size: [0.325, 0.325], yaw: -2.039, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [12.984, 0.541, 0.4]}, pose: [0.000, -6.222]}
  - {shape: {box: [0.541, 1.082, 0.4]}, pose: [-6.222, -5.410]}
  - {shape: {box: [11.361, 0.541, 0.4]}, pose: [0.811, -5.681]}
  - {shape: {box: [9.738, 1.623, 0.4]}, pose: [1.623, -4.599]}
  - {shape: {box: [2.164, 0.541, 0.4]}, pose: [-5.410, -4.599]}
  - {shape: {box: [2.705, 1.623, 0.4]}, pose: [-5.140, -3.517]}
  - {shape: {box: [9.197, 0.541, 0.4]}, pose: [1.893, -3.517]}
  - {shape: {box: [7.574, 1.623, 0.4]}, pose: [2.705, -2.435]}
  - {shape: {box: [4.328, 0.541, 0.4]}, pose: [-4.328, -2.435]}
  - {shape: {box: [4.869, 1.623, 0.4]}, pose: [-4.058, -1.353]}
  - {shape: {box: [7.033, 0.541, 0.4]}, pose: [2.976, -1.353]}
  - {shape: {box: [5.410, 1.623, 0.4]}, pose: [3.787, -0.271]}
  - {shape: {box: [6.492, 0.541, 0.4]}, pose: [-3.246, -0.271]}
  - {shape: {box: [7.033, 1.623, 0.4]}, pose: [-2.976, 0.811]}
  - {shape: {box: [4.869, 0.541, 0.4]}, pose: [4.057, 0.811]}
  - {shape: {box: [3.246, 1.623, 0.4]}, pose: [4.869, 1.893]}
  - {shape: {box: [8.656, 0.541, 0.4]}, pose: [-2.164, 1.893]}
  - {shape: {box: [9.197, 1.623, 0.4]}, pose: [-1.894, 2.976]}
  - {shape: {box: [2.705, 0.541, 0.4]}, pose: [5.139, 2.976]}
  - {shape: {box: [1.082, 1.623, 0.4]}, pose: [5.951, 4.057]}
  - {shape: {box: [10.820, 0.541, 0.4]}, pose: [-1.082, 4.057]}
  - {shape: {box: [11.361, 1.623, 0.4]}, pose: [-0.812, 5.139]}
  - {shape: {box: [0.541, 1.082, 0.4]}, pose: [6.222, 5.410]}
  - {shape: {box: [12.984, 0.541, 0.4]}, pose: [0.000, 6.222]}
