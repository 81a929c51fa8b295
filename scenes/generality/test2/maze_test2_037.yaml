# maze_test2_037: generality test2 problem of `regrasp scenes --family maze --set test2`.
# maze seed 2000037: agent_radius=0.240 corridor=1.34 cell=0.643 shape=cylinder object=0.309x0.309 size=11
# Layout ('#' wall cell, '.' free):
#   ###########
#   ###########
#   #..#..#..##
#   #..#..#..##
#   #.##.##.###
#   #..#..#.###
#   #.....#.###
#   #.#####.###
#   #..####..##
#   #........##
#   ###########
name: maze_test2_037
bounds: [-3.537, -3.537, 3.537, 3.537]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.286, -2.572]
object:
  shape: {cylinder: [0.154, 0.200]}
  start: [1.286, -2.572]
goal: {center: [-0.643, -0.643], size: [0.386, 0.386]}
obstacles:
  - {shape: {box: [7.073, 0.643, 0.4]}, pose: [0.000, -3.215]}
  - {shape: {box: [0.643, 5.144, 0.4]}, pose: [-3.215, -0.322]}
  - {shape: {box: [1.286, 1.286, 0.4]}, pose: [2.893, -2.251]}
  - {shape: {box: [2.572, 0.643, 0.4]}, pose: [-0.322, -1.929]}
  - {shape: {box: [3.215, 0.643, 0.4]}, pose: [-0.643, -1.286]}
  - {shape: {box: [1.929, 2.572, 0.4]}, pose: [2.572, -0.322]}
  - {shape: {box: [0.643, 1.286, 0.4]}, pose: [0.643, -0.322]}
  - {shape: {box: [0.643, 0.643, 0.4]}, pose: [-1.286, 0.000]}
  - {shape: {box: [1.286, 0.643, 0.4]}, pose: [-1.608, 0.643]}
  - {shape: {box: [1.286, 0.643, 0.4]}, pose: [0.321, 0.643]}
  - {shape: {box: [0.643, 1.286, 0.4]}, pose: [-1.286, 1.607]}
  - {shape: {box: [0.643, 1.286, 0.4]}, pose: [0.643, 1.607]}
  - {shape: {box: [1.286, 1.286, 0.4]}, pose: [2.893, 1.607]}
  - {shape: {box: [7.073, 1.286, 0.4]}, pose: [0.000, 2.893]}
