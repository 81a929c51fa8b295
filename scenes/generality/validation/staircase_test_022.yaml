# staircase_test_022: generality test problem of `regrasp scenes --family staircase --set test`.
# staircase seed 1000022: agent_radius=0.250 corridor=1.42 cell=0.710 shape=box object=0.483x0.483 corners=3 run=1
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
name: staircase_test_022
bounds: [-4.260, -4.260, 4.260, 4.260]
robot: robots/disc_agent_r250.urdf
agent_start: [-3.195, -3.195]
object:
  shape: {box: [0.483, 0.483, 0.200]}
  start: [-2.485, -2.485]
goal: {center: [2.485, 3.195], size: [0.426, 0.426]}
obstacles:
  - {shape: {box: [8.520, 0.710, 0.4]}, pose: [0.000, -3.905]}
  - {shape: {box: [0.710, 1.420, 0.4]}, pose: [-3.905, -2.840]}
  - {shape: {box: [6.390, 0.710, 0.4]}, pose: [1.065, -3.195]}
  - {shape: {box: [4.260, 2.130, 0.4]}, pose: [2.130, -1.775]}
  - {shape: {box: [2.840, 0.710, 0.4]}, pose: [-2.840, -1.775]}
  - {shape: {box: [3.550, 2.130, 0.4]}, pose: [-2.485, -0.355]}
  - {shape: {box: [3.550, 0.710, 0.4]}, pose: [2.485, -0.355]}
  - {shape: {box: [1.420, 2.130, 0.4]}, pose: [3.550, 1.065]}
  - {shape: {box: [5.680, 0.710, 0.4]}, pose: [-1.420, 1.065]}
  - {shape: {box: [6.390, 2.130, 0.4]}, pose: [-1.065, 2.485]}
  - {shape: {box: [0.710, 1.420, 0.4]}, pose: [3.905, 2.840]}
  - {shape: {box: [8.520, 0.710, 0.4]}, pose: [0.000, 3.905]}
