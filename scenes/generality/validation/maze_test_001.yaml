# maze_test_001: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000001: agent_radius=0.170 corridor=1.22 cell=0.415 shape=stick aspect=4 object=0.261x0.065 size=12
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..####..###
#   #........###
#   #.#####.####
#   #.##..#..###
#   #.##.....###
#   #.##########
#   #..####..###
#   #........###
#   ############
name: maze_test_001
bounds: [-2.490, -2.490, 2.490, 2.490]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.452, -1.867]
object:
  shape: {box: [0.261, 0.065, 0.200]}
  start: [0.623, 0.623]
goal: {center: [-0.622, -0.622], size: [0.249, 0.249]}
obstacles:
  - {shape: {box: [4.980, 0.415, 0.4]}, pose: [0.000, -2.282]}
  - {shape: {box: [0.415, 3.320, 0.4]}, pose: [-2.282, -0.415]}
  - {shape: {box: [1.245, 0.830, 0.4]}, pose: [1.868, -1.660]}
  - {shape: {box: [1.660, 0.415, 0.4]}, pose: [-0.415, -1.452]}
  - {shape: {box: [4.150, 0.415, 0.4]}, pose: [0.415, -1.037]}
  - {shape: {box: [0.830, 0.830, 0.4]}, pose: [-1.245, -0.415]}
  - {shape: {box: [1.245, 0.830, 0.4]}, pose: [1.868, -0.415]}
  - {shape: {box: [0.415, 0.415, 0.4]}, pose: [0.208, -0.208]}
  - {shape: {box: [2.075, 0.415, 0.4]}, pose: [-0.622, 0.208]}
  - {shape: {box: [1.660, 0.415, 0.4]}, pose: [1.660, 0.208]}
  - {shape: {box: [1.245, 0.830, 0.4]}, pose: [1.868, 0.830]}
  - {shape: {box: [1.660, 0.415, 0.4]}, pose: [-0.415, 1.038]}
  - {shape: {box: [4.980, 1.245, 0.4]}, pose: [0.000, 1.868]}
