# staircase_test2_016: generality test2 problem of `regrasp scenes --family staircase --set test2`.
# staircase seed 2000016: agent_radius=0.110 corridor=1.16 cell=0.255 shape=box object=0.150x0.150 corners=3 run=1
# Layout ('#' wall cell, '.' free):
#   ############
#   #########..#
#   #########..#
#   #########.##
#   ########..##
#   #####.....##
#   #####..#####
#   #####.######
#   ####..######
#   #.....######
#   #..#########
#   ############
name: staircase_test2_016
bounds: [-1.530, -1.530, 1.530, 1.530]
robot: robots/disc_agent_r110.urdf
agent_start: [-0.893, -1.147]
object:
  shape: {box: [0.150, 0.150, 0.200]}
  start: [-0.893, -0.893]
goal: {center: [0.892, 1.148], size: [0.153, 0.153]}
obstacles:
  - {shape: {box: [3.060, 0.255, 0.4]}, pose: [0.000, -1.403]}
  - {shape: {box: [0.255, 0.510, 0.4]}, pose: [-1.403, -1.020]}
  - {shape: {box: [2.295, 0.255, 0.4]}, pose: [0.383, -1.147]}
  - {shape: {box: [1.530, 0.765, 0.4]}, pose: [0.765, -0.637]}
  - {shape: {box: [1.020, 0.255, 0.4]}, pose: [-1.020, -0.637]}
  - {shape: {box: [1.275, 0.765, 0.4]}, pose: [-0.893, -0.127]}
  - {shape: {box: [1.275, 0.255, 0.4]}, pose: [0.892, -0.127]}
  - {shape: {box: [0.510, 0.765, 0.4]}, pose: [1.275, 0.383]}
  - {shape: {box: [2.040, 0.255, 0.4]}, pose: [-0.510, 0.383]}
  - {shape: {box: [2.295, 0.765, 0.4]}, pose: [-0.383, 0.892]}
  - {shape: {box: [0.255, 0.510, 0.4]}, pose: [1.403, 1.020]}
  - {shape: {box: [3.060, 0.255, 0.4]}, pose: [0.000, 1.403]}
