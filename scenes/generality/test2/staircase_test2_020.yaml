# staircase_test2_020: generality test2 problem of `regrasp scenes --family staircase --set test2`.
# staircase seed 2000020: agent_radius=0.250 corridor=1.30 cell=0.650 shape=box object=0.306x0.306 corners=1 run=1
# Layout ('#' wall cell, '.' free):
#   ########
#   #####..#
#   #####..#
#   #####.##
#   ####..##
#   #.....##
#   #..#####
#   ########
name: staircase_test2_020
bounds: [-2.600, -2.600, 2.600, 2.600]
robot: robots/disc_agent_r250.urdf
agent_start: [-1.625, -0.975]
object:
  shape: {box: [0.306, 0.306, 0.200]}
  start: [-0.975, -0.975]
goal: {center: [0.975, 1.625], size: [0.390, 0.390]}
obstacles:
  - {shape: {box: [5.200, 0.650, 0.4]}, pose: [0.000, -2.275]}
  - {shape: {box: [0.650, 1.300, 0.4]}, pose: [-2.275, -1.300]}
  - {shape: {box: [3.250, 0.650, 0.4]}, pose: [0.975, -1.625]}
  - {shape: {box: [1.300, 1.950, 0.4]}, pose: [1.950, -0.325]}
  - {shape: {box: [2.600, 0.650, 0.4]}, pose: [-1.300, -0.325]}
  - {shape: {box: [3.250, 1.950, 0.4]}, pose: [-0.975, 0.975]}
  - {shape: {box: [0.650, 1.300, 0.4]}, pose: [2.275, 1.300]}
  - {shape: {box: [5.200, 0.650, 0.4]}, pose: [0.000, 2.275]}
