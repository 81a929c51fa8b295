# maze_test2_047: generality test2 problem of `regrasp scenes --family maze --set test2`.
# maze seed 2000047: agent_radius=0.190 corridor=1.43 cell=0.543 shape=cylinder object=0.358x0.358 size=8
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #..#..##
#   #.##.###
#   #..#..##
#   #.....##
#   ########
name: maze_test2_047
bounds: [-2.172, -2.172, 2.172, 2.172]
robot: robots/disc_agent_r190.urdf
agent_start: [0.815, 0.272]
object:
  shape: {cylinder: [0.179, 0.200]}
  start: [-1.358, 0.272]
goal: {center: [0.272, 0.272], size: [0.326, 0.326]}
obstacles:
  - {shape: {box: [4.344, 0.543, 0.4]}, pose: [0.000, -1.901]}
  - {shape: {box: [0.543, 2.715, 0.4]}, pose: [-1.901, -0.272]}
  - {shape: {box: [1.086, 1.086, 0.4]}, pose: [1.629, -1.086]}
  - {shape: {box: [0.543, 0.543, 0.4]}, pose: [-0.272, -0.815]}
  - {shape: {box: [1.086, 0.543, 0.4]}, pose: [-0.543, -0.272]}
  - {shape: {box: [1.629, 0.543, 0.4]}, pose: [1.357, -0.272]}
  - {shape: {box: [0.543, 1.086, 0.4]}, pose: [-0.272, 0.543]}
  - {shape: {box: [1.086, 1.086, 0.4]}, pose: [1.629, 0.543]}
  - {shape: {box: [4.344, 1.086, 0.4]}, pose: [0.000, 1.629]}
