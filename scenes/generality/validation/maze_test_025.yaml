# maze_test_025: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000025: agent_radius=0.210 corridor=1.49 cell=0.626 shape=stick aspect=3 object=0.257x0.086 size=9
# Layout ('#' wall cell, '.' free):
#   #########
#   #########
#   #########
#   #..#..###
#   #..#..###
#   #.##.####
#   #..#..###
#   #.....###
#   #########
name: maze_test_025
bounds: [-2.817, -2.817, 2.817, 2.817]
robot: robots/disc_agent_r210.urdf
agent_start: [0.626, 0.626]
object:
  shape: {box: [0.257, 0.086, 0.200]}
  start: [0.000, 0.000]
goal: {center: [-1.878, 0.000], size: [0.376, 0.376]}
obstacles:
  - {shape: {box: [5.634, 0.626, 0.4]}, pose: [0.000, -2.504]}
  - {shape: {box: [0.626, 3.130, 0.4]}, pose: [-2.504, -0.626]}
  - {shape: {box: [1.878, 1.252, 0.4]}, pose: [1.878, -1.565]}
  - {shape: {box: [0.626, 0.626, 0.4]}, pose: [-0.626, -1.252]}
  - {shape: {box: [1.252, 0.626, 0.4]}, pose: [-0.939, -0.626]}
  - {shape: {box: [2.504, 0.626, 0.4]}, pose: [1.565, -0.626]}
  - {shape: {box: [0.626, 1.252, 0.4]}, pose: [-0.626, 0.313]}
  - {shape: {box: [1.878, 1.252, 0.4]}, pose: [1.878, 0.313]}
  - {shape: {box: [5.634, 1.878, 0.4]}, pose: [0.000, 1.878]}
