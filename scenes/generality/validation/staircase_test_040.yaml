# staircase_test_040: generality test problem of `regrasp scenes --family staircase --set test`.
# staircase seed 1000040: agent_radius=0.200 corridor=1.17 cell=0.468 shape=stick aspect=2 object=0.141x0.281 corners=1 run=3
# Layout ('#' wall cell, '.' free):
#   ##########
#   #######..#
#   #######..#
#   #######.##
#   #######.##
#   #######.##
#   ######..##
#   #.......##
#   #..#######
#   ##########
name: staircase_test_040
bounds: [-2.340, -2.340, 2.340, 2.340]
robot: robots/disc_agent_r200.urdf
agent_start: [-1.638, -1.638]
object:
  shape: {box: [0.141, 0.281, 0.200]}
  start: [-1.170, -1.170]
goal: {center: [1.170, 1.638], size: [0.281, 0.281]}
obstacles:
  - {shape: {box: [4.680, 0.468, 0.4]}, pose: [0.000, -2.106]}
  - {shape: {box: [0.468, 0.936, 0.4]}, pose: [-2.106, -1.404]}
  - {shape: {box: [3.276, 0.468, 0.4]}, pose: [0.702, -1.638]}
  - {shape: {box: [0.936, 2.340, 0.4]}, pose: [1.872, -0.234]}
  - {shape: {box: [2.808, 0.468, 0.4]}, pose: [-0.936, -0.702]}
  - {shape: {box: [3.276, 2.340, 0.4]}, pose: [-0.702, 0.702]}
  - {shape: {box: [0.468, 0.936, 0.4]}, pose: [2.106, 1.404]}
  - {shape: {box: [4.680, 0.468, 0.4]}, pose: [0.000, 2.106]}
