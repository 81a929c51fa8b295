# yawed-staircase_test3_017: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.432 rad is 2.141 rad from the start yaw -0.709 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 3000025: agent_radius=0.220 corridor=1.31 cell=0.576 shape=box object=0.305x0.305 corners=7 run=2 yaw=-0.709 goal_yaw=1.432 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########################
#   #####################..#
#   #####################..#
#   #####################.##
#   #####################.##
#   ####################..##
#   ################......##
#   ################..######
#   ################.#######
#   ################.#######
#   ###############..#######
#   ###########......#######
#   ###########..###########
#   ###########.############
#   ###########.############
#   ##########..############
#   ######......############
#   ######..################
#   ######.#################
#   ######.#################
#   #####..#################
#   #......#################
#   #..#####################
#   ########################
name: yawed-staircase_test3_017_2dof
bounds: [-6.912, -6.912, 6.912, 6.912]
robot: robots/disc_agent_r220.urdf
agent_start: [-6.048, -6.048]
object:
  shape: {box: [0.305, 0.305, 0.200]}
  start: [-5.472, -5.472, -0.709]
goal: {center: [5.472, 6.048], size: [0.346, 0.346], yaw: 1.432, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [13.824, 0.576, 0.4]}, pose: [0.000, -6.624]}
  - {shape: {box: [0.576, 1.152, 0.4]}, pose: [-6.624, -5.760]}
  - {shape: {box: [12.096, 0.576, 0.4]}, pose: [0.864, -6.048]}
  - {shape: {box: [9.792, 2.304, 0.4]}, pose: [2.016, -4.608]}
  - {shape: {box: [2.880, 0.576, 0.4]}, pose: [-5.472, -4.896]}
  - {shape: {box: [3.456, 2.304, 0.4]}, pose: [-5.184, -3.456]}
  - {shape: {box: [9.216, 0.576, 0.4]}, pose: [2.304, -3.168]}
  - {shape: {box: [6.912, 2.304, 0.4]}, pose: [3.456, -1.728]}
  - {shape: {box: [5.760, 0.576, 0.4]}, pose: [-4.032, -2.016]}
  - {shape: {box: [6.336, 2.304, 0.4]}, pose: [-3.744, -0.576]}
  - {shape: {box: [6.336, 0.576, 0.4]}, pose: [3.744, -0.288]}
  - {shape: {box: [4.032, 2.304, 0.4]}, pose: [4.896, 1.152]}
  - {shape: {box: [8.640, 0.576, 0.4]}, pose: [-2.592, 0.864]}
  - {shape: {box: [9.216, 2.304, 0.4]}, pose: [-2.304, 2.304]}
  - {shape: {box: [3.456, 0.576, 0.4]}, pose: [5.184, 2.592]}
  - {shape: {box: [1.152, 2.304, 0.4]}, pose: [6.336, 4.032]}
  - {shape: {box: [11.520, 0.576, 0.4]}, pose: [-1.152, 3.744]}
  - {shape: {box: [12.096, 2.304, 0.4]}, pose: [-0.864, 5.184]}
  - {shape: {box: [0.576, 1.152, 0.4]}, pose: [6.624, 5.760]}
  - {shape: {box: [13.824, 0.576, 0.4]}, pose: [0.000, 6.624]}
