# maze_test_036: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000036: agent_radius=0.200 corridor=1.47 cell=0.588 shape=cylinder object=0.376x0.376 size=9
# Layout ('#' wall cell, '.' free):
#   #########
#   #########
#   #########
#   #..#..###
#   #.....###
#   #.#######
#   #..#..###
#   #.....###
#   #########
name: maze_test_036
bounds: [-2.646, -2.646, 2.646, 2.646]
robot: robots/disc_agent_r200.urdf
agent_start: [-0.588, -1.764]
object:
  shape: {cylinder: [0.188, 0.200]}
  start: [-1.764, 0.000]
goal: {center: [0.000, -1.764], size: [0.353, 0.353]}
obstacles:
  - {shape: {box: [5.292, 0.588, 0.4]}, pose: [0.000, -2.352]}
  - {shape: {box: [0.588, 2.940, 0.4]}, pose: [-2.352, -0.588]}
  - {shape: {box: [1.764, 1.176, 0.4]}, pose: [1.764, -1.470]}
  - {shape: {box: [0.588, 0.588, 0.4]}, pose: [-0.588, -1.176]}
  - {shape: {box: [4.116, 0.588, 0.4]}, pose: [0.588, -0.588]}
  - {shape: {box: [1.764, 1.176, 0.4]}, pose: [1.764, 0.294]}
  - {shape: {box: [0.588, 0.588, 0.4]}, pose: [-0.588, 0.588]}
  - {shape: {box: [5.292, 1.764, 0.4]}, pose: [0.000, 1.764]}
