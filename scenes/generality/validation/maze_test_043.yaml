# maze_test_043: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000043: agent_radius=0.160 corridor=1.21 cell=0.387 shape=cylinder object=0.221x0.221 size=12
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..#..#..###
#   #........###
#   ####.##.####
#   #..#..#.####
#   #.....#.####
#   #.#####.####
#   #..#..#..###
#   #.....#..###
#   ############
name: maze_test_043
bounds: [-2.322, -2.322, 2.322, 2.322]
robot: robots/disc_agent_r160.urdf
agent_start: [-0.968, 0.580]
object:
  shape: {cylinder: [0.111, 0.200]}
  start: [0.580, -1.742]
goal: {center: [-0.581, -1.742], size: [0.232, 0.232]}
obstacles:
  - {shape: {box: [4.644, 0.387, 0.4]}, pose: [0.000, -2.128]}
  - {shape: {box: [0.387, 1.935, 0.4]}, pose: [-2.128, -0.968]}
  - {shape: {box: [0.387, 0.774, 0.4]}, pose: [0.194, -1.548]}
  - {shape: {box: [1.161, 0.774, 0.4]}, pose: [1.742, -1.548]}
  - {shape: {box: [0.387, 0.387, 0.4]}, pose: [-0.968, -1.355]}
  - {shape: {box: [1.935, 0.387, 0.4]}, pose: [-0.581, -0.968]}
  - {shape: {box: [1.548, 1.548, 0.4]}, pose: [1.548, -0.387]}
  - {shape: {box: [0.387, 0.774, 0.4]}, pose: [0.194, -0.387]}
  - {shape: {box: [0.387, 0.387, 0.4]}, pose: [-0.968, -0.194]}
  - {shape: {box: [1.548, 0.387, 0.4]}, pose: [-1.548, 0.194]}
  - {shape: {box: [0.774, 0.387, 0.4]}, pose: [0.000, 0.194]}
  - {shape: {box: [0.387, 0.774, 0.4]}, pose: [-2.128, 0.774]}
  - {shape: {box: [1.161, 0.774, 0.4]}, pose: [1.742, 0.774]}
  - {shape: {box: [0.387, 0.387, 0.4]}, pose: [-0.968, 0.968]}
  - {shape: {box: [0.387, 0.387, 0.4]}, pose: [0.194, 0.968]}
  - {shape: {box: [4.644, 1.161, 0.4]}, pose: [0.000, 1.742]}
