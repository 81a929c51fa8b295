# staircase_test2_023: generality test2 problem of `regrasp scenes --family staircase --set test2`.
# staircase seed 2000023: agent_radius=0.110 corridor=1.47 cell=0.323 shape=cylinder object=0.162x0.162 corners=2 run=3
# Layout ('#' wall cell, '.' free):
#   ###############
#   ############..#
#   #######.......#
#   #######..######
#   #######.#######
#   #######.#######
#   #######.#######
#   ######..#######
#   #.......#######
#   #..############
#   ###############
name: staircase_test2_023
bounds: [-2.422, -1.776, 2.422, 1.776]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.615, -1.292]
object:
  shape: {cylinder: [0.081, 0.200]}
  start: [-1.615, -0.969]
goal: {center: [1.938, 0.969], size: [0.194, 0.194]}
obstacles:
  - {shape: {box: [4.845, 0.323, 0.4]}, pose: [0.000, -1.615]}
  - {shape: {box: [0.323, 0.646, 0.4]}, pose: [-2.261, -1.131]}
  - {shape: {box: [3.876, 0.323, 0.4]}, pose: [0.485, -1.292]}
  - {shape: {box: [2.261, 1.615, 0.4]}, pose: [1.292, -0.323]}
  - {shape: {box: [1.938, 0.323, 0.4]}, pose: [-1.453, -0.646]}
  - {shape: {box: [2.261, 1.615, 0.4]}, pose: [-1.292, 0.323]}
  - {shape: {box: [1.938, 0.323, 0.4]}, pose: [1.454, 0.646]}
  - {shape: {box: [0.323, 0.646, 0.4]}, pose: [2.261, 1.131]}
  - {shape: {box: [3.876, 0.323, 0.4]}, pose: [-0.484, 1.292]}
  - {shape: {box: [4.845, 0.323, 0.4]}, pose: [0.000, 1.615]}
