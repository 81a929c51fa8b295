# maze_test_014: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000014: agent_radius=0.170 corridor=1.27 cell=0.432 shape=stick aspect=3 object=0.229x0.076 size=8
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #..#..##
#   #.##.###
#   #..#..##
#   #.....##
#   ########
name: maze_test_014
bounds: [-1.728, -1.728, 1.728, 1.728]
robot: robots/disc_agent_r170.urdf
agent_start: [-0.216, -1.080]
object:
  shape: {box: [0.229, 0.076, 0.200]}
  start: [0.216, 0.216]
goal: {center: [-1.080, 0.216], size: [0.259, 0.259]}
obstacles:
  - {shape: {box: [3.456, 0.432, 0.4]}, pose: [0.000, -1.512]}
  - {shape: {box: [0.432, 2.160, 0.4]}, pose: [-1.512, -0.216]}
  - {shape: {box: [0.864, 0.864, 0.4]}, pose: [1.296, -0.864]}
  - {shape: {box: [0.432, 0.432, 0.4]}, pose: [-0.216, -0.648]}
  - {shape: {box: [0.864, 0.432, 0.4]}, pose: [-0.432, -0.216]}
  - {shape: {box: [1.296, 0.432, 0.4]}, pose: [1.080, -0.216]}
  - {shape: {box: [0.432, 0.864, 0.4]}, pose: [-0.216, 0.432]}
  - {shape: {box: [0.864, 0.864, 0.4]}, pose: [1.296, 0.432]}
  - {shape: {box: [3.456, 0.864, 0.4]}, pose: [0.000, 1.296]}
