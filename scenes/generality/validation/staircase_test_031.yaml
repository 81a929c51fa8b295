# staircase_test_031: generality test problem of `regrasp scenes --family staircase --set test`.
# staircase seed 1000031: agent_radius=0.250 corridor=1.17 cell=0.585 shape=stick aspect=5 object=0.316x0.063 corners=3 run=1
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
name: staircase_test_031
bounds: [-3.510, -3.510, 3.510, 3.510]
robot: robots/disc_agent_r250.urdf
agent_start: [-2.047, -2.632]
object:
  shape: {box: [0.316, 0.063, 0.200]}
  start: [-2.047, -2.047]
goal: {center: [2.047, 2.633], size: [0.351, 0.351]}
obstacles:
  - {shape: {box: [7.020, 0.585, 0.4]}, pose: [0.000, -3.217]}
  - {shape: {box: [0.585, 1.170, 0.4]}, pose: [-3.217, -2.340]}
  - {shape: {box: [5.265, 0.585, 0.4]}, pose: [0.877, -2.632]}
  - {shape: {box: [3.510, 1.755, 0.4]}, pose: [1.755, -1.462]}
  - {shape: {box: [2.340, 0.585, 0.4]}, pose: [-2.340, -1.462]}
  - {shape: {box: [2.925, 1.755, 0.4]}, pose: [-2.047, -0.292]}
  - {shape: {box: [2.925, 0.585, 0.4]}, pose: [2.047, -0.292]}
  - {shape: {box: [1.170, 1.755, 0.4]}, pose: [2.925, 0.877]}
  - {shape: {box: [4.680, 0.585, 0.4]}, pose: [-1.170, 0.877]}
  - {shape: {box: [5.265, 1.755, 0.4]}, pose: [-0.877, 2.047]}
  - {shape: {box: [0.585, 1.170, 0.4]}, pose: [3.217, 2.340]}
  - {shape: {box: [7.020, 0.585, 0.4]}, pose: [0.000, 3.217]}
