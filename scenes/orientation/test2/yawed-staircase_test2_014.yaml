# yawed-staircase_test2_014: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 270deg, 20 yaw step(s) of 2.5 deg (grid 0.020 m, 5389418 nodes expanded)
# needs a turn: the goal yaw -0.264 rad is 0.712 rad from the start yaw -0.976 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000019: agent_radius=0.240 corridor=1.50 cell=0.720 shape=cylinder object=0.331x0.331 corners=9 run=1 yaw=-0.976 goal_yaw=-0.264 yaw_tolerance=0.200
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
name: yawed-staircase_test2_014
bounds: [-8.640, -8.640, 8.640, 8.640]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-7.560, -6.840]
object:
  shape: {cylinder: [0.166, 0.200]}
  start: [-6.840, -6.840, -0.976]
goal: {center: [6.840, 7.560], size: [0.432, 0.432], yaw: -0.264, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [17.280, 0.720, 0.4]}, pose: [0.000, -8.280]}
  - {shape: {box: [0.720, 1.440, 0.4]}, pose: [-8.280, -7.200]}
  - {shape: {box: [15.120, 0.720, 0.4]}, pose: [1.080, -7.560]}
  - {shape: {box: [12.960, 2.160, 0.4]}, pose: [2.160, -6.120]}
  - {shape: {box: [2.880, 0.720, 0.4]}, pose: [-7.200, -6.120]}
  - {shape: {box: [3.600, 2.160, 0.4]}, pose: [-6.840, -4.680]}
  - {shape: {box: [12.240, 0.720, 0.4]}, pose: [2.520, -4.680]}
  - {shape: {box: [10.080, 2.160, 0.4]}, pose: [3.600, -3.240]}
  - {shape: {box: [5.760, 0.720, 0.4]}, pose: [-5.760, -3.240]}
  - {shape: {box: [6.480, 2.160, 0.4]}, pose: [-5.400, -1.800]}
  - {shape: {box: [9.360, 0.720, 0.4]}, pose: [3.960, -1.800]}
  - {shape: {box: [7.200, 2.160, 0.4]}, pose: [5.040, -0.360]}
  - {shape: {box: [8.640, 0.720, 0.4]}, pose: [-4.320, -0.360]}
  - {shape: {box: [9.360, 2.160, 0.4]}, pose: [-3.960, 1.080]}
  - {shape: {box: [6.480, 0.720, 0.4]}, pose: [5.400, 1.080]}
  - {shape: {box: [4.320, 2.160, 0.4]}, pose: [6.480, 2.520]}
  - {shape: {box: [11.520, 0.720, 0.4]}, pose: [-2.880, 2.520]}
  - {shape: {box: [12.240, 2.160, 0.4]}, pose: [-2.520, 3.960]}
  - {shape: {box: [3.600, 0.720, 0.4]}, pose: [6.840, 3.960]}
  - {shape: {box: [1.440, 2.160, 0.4]}, pose: [7.920, 5.400]}
  - {shape: {box: [14.400, 0.720, 0.4]}, pose: [-1.440, 5.400]}
  - {shape: {box: [15.120, 2.160, 0.4]}, pose: [-1.080, 6.840]}
  - {shape: {box: [0.720, 1.440, 0.4]}, pose: [8.280, 7.200]}
  - {shape: {box: [17.280, 0.720, 0.4]}, pose: [0.000, 8.280]}
