# serpentine_test2_040: generality test2 problem of `regrasp scenes --family serpentine --set test2`.
# serpentine seed 2000040: agent_radius=0.150 corridor=1.23 cell=0.369 shape=box object=0.236x0.236 corners=3 run=9
# Layout ('#' wall cell, '.' free):
#   ################
#   #..#############
#   #..#############
#   ##.#############
#   ##..############
#   ##.............#
#   #############..#
#   ##############.#
#   #############..#
#   ##.............#
#   ##..############
#   ################
name: serpentine_test2_040
bounds: [-2.952, -2.214, 2.952, 2.214]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.030, -1.292]
object:
  shape: {box: [0.236, 0.236, 0.200]}
  start: [-1.660, -1.292]
goal: {center: [-2.030, 1.660], size: [0.221, 0.221]}
obstacles:
  - {shape: {box: [5.904, 0.369, 0.4]}, pose: [0.000, -2.030]}
  - {shape: {box: [0.738, 0.738, 0.4]}, pose: [-2.583, -1.476]}
  - {shape: {box: [4.428, 0.369, 0.4]}, pose: [0.738, -1.660]}
  - {shape: {box: [0.369, 1.845, 0.4]}, pose: [2.768, -0.554]}
  - {shape: {box: [4.797, 0.369, 0.4]}, pose: [-0.554, -0.922]}
  - {shape: {box: [5.166, 0.369, 0.4]}, pose: [-0.369, -0.554]}
  - {shape: {box: [4.797, 0.369, 0.4]}, pose: [-0.554, -0.184]}
  - {shape: {box: [0.738, 1.107, 0.4]}, pose: [-2.583, 0.554]}
  - {shape: {box: [4.428, 0.369, 0.4]}, pose: [0.738, 0.554]}
  - {shape: {box: [4.797, 1.107, 0.4]}, pose: [0.554, 1.292]}
  - {shape: {box: [0.369, 0.738, 0.4]}, pose: [-2.768, 1.476]}
  - {shape: {box: [5.904, 0.369, 0.4]}, pose: [0.000, 2.030]}
