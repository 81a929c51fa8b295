# maze_test2_041: generality test2 problem of `regrasp scenes --family maze --set test2`.
# maze seed 2000041: agent_radius=0.100 corridor=1.23 cell=0.246 shape=box object=0.140x0.140 size=12
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..####..###
#   #........###
#   #.#####.####
#   #.##..#.####
#   #.##..#.####
#   #.##.##.####
#   #..#..#..###
#   #..#.....###
#   ############
name: maze_test2_041
bounds: [-1.476, -1.476, 1.476, 1.476]
robot: robots/disc_agent_r100.urdf
agent_start: [0.369, 0.615]
object:
  shape: {box: [0.140, 0.140, 0.200]}
  start: [0.369, -1.107]
goal: {center: [-1.107, -1.107], size: [0.148, 0.148]}
obstacles:
  - {shape: {box: [2.952, 0.246, 0.4]}, pose: [0.000, -1.353]}
  - {shape: {box: [0.246, 1.968, 0.4]}, pose: [-1.353, -0.246]}
  - {shape: {box: [0.246, 0.492, 0.4]}, pose: [-0.615, -0.984]}
  - {shape: {box: [0.738, 0.492, 0.4]}, pose: [1.107, -0.984]}
  - {shape: {box: [0.246, 0.246, 0.4]}, pose: [0.123, -0.861]}
  - {shape: {box: [0.492, 0.738, 0.4]}, pose: [-0.738, -0.369]}
  - {shape: {box: [0.492, 0.246, 0.4]}, pose: [0.000, -0.615]}
  - {shape: {box: [0.984, 0.984, 0.4]}, pose: [0.984, -0.246]}
  - {shape: {box: [0.246, 0.492, 0.4]}, pose: [0.123, -0.246]}
  - {shape: {box: [1.230, 0.246, 0.4]}, pose: [-0.369, 0.123]}
  - {shape: {box: [0.738, 0.492, 0.4]}, pose: [1.107, 0.492]}
  - {shape: {box: [0.984, 0.246, 0.4]}, pose: [-0.246, 0.615]}
  - {shape: {box: [2.952, 0.738, 0.4]}, pose: [0.000, 1.107]}
