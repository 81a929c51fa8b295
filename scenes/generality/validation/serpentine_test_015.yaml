# serpentine_test_015: generality test problem of `regrasp scenes --family serpentine --set test`.
# serpentine seed 1000015: agent_radius=0.130 corridor=1.23 cell=0.320 shape=cylinder object=0.144x0.144 corners=3 run=11
# Layout ('#' wall cell, '.' free):
#   ##################
#   #..###############
#   #..###############
#   ##.###############
#   ##..##############
#   ##...............#
#   ###############..#
#   ################.#
#   ###############..#
#   ##...............#
#   ##..##############
#   ##################
name: serpentine_test_015
bounds: [-2.880, -1.920, 2.880, 1.920]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.760, -1.440]
object:
  shape: {cylinder: [0.072, 0.200]}
  start: [-1.760, -1.120]
goal: {center: [-2.080, 1.440], size: [0.192, 0.192]}
obstacles:
  - {shape: {box: [5.760, 0.320, 0.4]}, pose: [0.000, -1.760]}
  - {shape: {box: [0.640, 0.640, 0.4]}, pose: [-2.560, -1.280]}
  - {shape: {box: [4.480, 0.320, 0.4]}, pose: [0.640, -1.440]}
  - {shape: {box: [0.320, 1.600, 0.4]}, pose: [2.720, -0.480]}
  - {shape: {box: [4.800, 0.320, 0.4]}, pose: [-0.480, -0.800]}
  - {shape: {box: [5.120, 0.320, 0.4]}, pose: [-0.320, -0.480]}
  - {shape: {box: [4.800, 0.320, 0.4]}, pose: [-0.480, -0.160]}
  - {shape: {box: [0.640, 0.960, 0.4]}, pose: [-2.560, 0.480]}
  - {shape: {box: [4.480, 0.320, 0.4]}, pose: [0.640, 0.480]}
  - {shape: {box: [4.800, 0.960, 0.4]}, pose: [0.480, 1.120]}
  - {shape: {box: [0.320, 0.640, 0.4]}, pose: [-2.720, 1.280]}
  - {shape: {box: [5.760, 0.320, 0.4]}, pose: [0.000, 1.760]}
