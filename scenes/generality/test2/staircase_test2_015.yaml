# staircase_test2_015: generality test2 problem of `regrasp scenes --family staircase --set test2`.
# staircase seed 2000015: agent_radius=0.170 corridor=1.22 cell=0.415 shape=stick aspect=4 object=0.257x0.064 corners=1 run=2
# Layout ('#' wall cell, '.' free):
#   #########
#   ######..#
#   ######..#
#   ######.##
#   ######.##
#   #####..##
#   #......##
#   #..######
#   #########
name: staircase_test2_015
bounds: [-1.867, -1.867, 1.867, 1.867]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.245, -1.245]
object:
  shape: {box: [0.257, 0.064, 0.200]}
  start: [-0.830, -0.830]
goal: {center: [0.830, 1.245], size: [0.249, 0.249]}
obstacles:
  - {shape: {box: [3.735, 0.415, 0.4]}, pose: [0.000, -1.660]}
  - {shape: {box: [0.415, 0.830, 0.4]}, pose: [-1.660, -1.038]}
  - {shape: {box: [2.490, 0.415, 0.4]}, pose: [0.622, -1.245]}
  - {shape: {box: [0.830, 1.660, 0.4]}, pose: [1.452, -0.208]}
  - {shape: {box: [2.075, 0.415, 0.4]}, pose: [-0.830, -0.415]}
  - {shape: {box: [2.490, 1.660, 0.4]}, pose: [-0.623, 0.622]}
  - {shape: {box: [0.415, 0.830, 0.4]}, pose: [1.660, 1.037]}
  - {shape: {box: [3.735, 0.415, 0.4]}, pose: [0.000, 1.660]}
