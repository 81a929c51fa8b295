# serpentine_test_035: generality test problem of `regrasp scenes --family serpentine --set test`.
# serpentine seed 1000035: agent_radius=0.250 corridor=1.20 cell=0.600 shape=cylinder object=0.240x0.240 corners=2 run=11
# Layout ('#' wall cell, '.' free):
#   #################
#   #..##############
#   #...............#
#   ##############..#
#   ###############.#
#   ##############..#
#   #...............#
#   #..##############
#   #################
name: serpentine_test_035
bounds: [-5.100, -2.700, 5.100, 2.700]
robot: robots/disc_agent_r250.urdf
agent_start: [-4.200, -1.200]
object:
  shape: {cylinder: [0.120, 0.200]}
  start: [-3.600, -1.200]
goal: {center: [-4.200, 1.200], size: [0.360, 0.360]}
obstacles:
  - {shape: {box: [10.200, 0.600, 0.4]}, pose: [0.000, -2.400]}
  - {shape: {box: [0.600, 1.200, 0.4]}, pose: [-4.800, -1.500]}
  - {shape: {box: [8.400, 0.600, 0.4]}, pose: [0.900, -1.800]}
  - {shape: {box: [0.600, 3.000, 0.4]}, pose: [4.800, 0.000]}
  - {shape: {box: [8.400, 0.600, 0.4]}, pose: [-0.900, -0.600]}
  - {shape: {box: [9.000, 0.600, 0.4]}, pose: [-0.600, 0.000]}
  - {shape: {box: [8.400, 0.600, 0.4]}, pose: [-0.900, 0.600]}
  - {shape: {box: [0.600, 1.200, 0.4]}, pose: [-4.800, 1.500]}
  - {shape: {box: [8.400, 0.600, 0.4]}, pose: [0.900, 1.800]}
  - {shape: {box: [10.200, 0.600, 0.4]}, pose: [0.000, 2.400]}
