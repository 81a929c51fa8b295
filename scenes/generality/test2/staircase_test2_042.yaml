# staircase_test2_042: generality test2 problem of `regrasp scenes --family staircase --set test2`.
# staircase seed 2000042: agent_radius=0.140 corridor=1.33 cell=0.372 shape=ell object=0.249x0.249 corners=2 run=1
# Layout ('#' wall cell, '.' free):
#   ###########
#   ########..#
#   #####.....#
#   #####..####
#   #####.#####
#   ####..#####
#   #.....#####
#   #..########
#   ###########
name: staircase_test2_042
bounds: [-2.046, -1.674, 2.046, 1.674]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.488, -0.744]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.415}}
  start: [-1.116, -0.744]
goal: {center: [1.488, 0.744], size: [0.223, 0.223]}
obstacles:
  - {shape: {box: [4.092, 0.372, 0.4]}, pose: [0.000, -1.488]}
  - {shape: {box: [0.372, 0.744, 0.4]}, pose: [-1.860, -0.930]}
  - {shape: {box: [2.976, 0.372, 0.4]}, pose: [0.558, -1.116]}
  - {shape: {box: [1.860, 1.116, 0.4]}, pose: [1.116, -0.372]}
  - {shape: {box: [1.488, 0.372, 0.4]}, pose: [-1.302, -0.372]}
  - {shape: {box: [1.860, 1.116, 0.4]}, pose: [-1.116, 0.372]}
  - {shape: {box: [1.488, 0.372, 0.4]}, pose: [1.302, 0.372]}
  - {shape: {box: [0.372, 0.744, 0.4]}, pose: [1.860, 0.930]}
  - {shape: {box: [2.976, 0.372, 0.4]}, pose: [-0.558, 1.116]}
  - {shape: {box: [4.092, 0.372, 0.4]}, pose: [0.000, 1.488]}
