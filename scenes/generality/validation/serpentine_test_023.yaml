# serpentine_test_023: generality test problem of `regrasp scenes --family serpentine --set test`.
# serpentine seed 1000023: agent_radius=0.200 corridor=1.38 cell=0.552 shape=cylinder object=0.237x0.237 corners=4 run=11
# Layout ('#' wall cell, '.' free):
#   #################
#   ##############..#
#   #...............#
#   #..##############
#   #.###############
#   #..##############
#   #...............#
#   ##############..#
#   ###############.#
#   ##############..#
#   #...............#
#   #..##############
#   #################
name: serpentine_test_023
bounds: [-4.692, -3.588, 4.692, 3.588]
robot: robots/disc_agent_r200.urdf
agent_start: [-3.864, -2.760]
object:
  shape: {cylinder: [0.118, 0.200]}
  start: [-3.312, -2.208]
goal: {center: [3.864, 2.208], size: [0.331, 0.331]}
obstacles:
  - {shape: {box: [9.384, 0.552, 0.4]}, pose: [0.000, -3.312]}
  - {shape: {box: [0.552, 1.104, 0.4]}, pose: [-4.416, -2.484]}
  - {shape: {box: [7.728, 0.552, 0.4]}, pose: [0.828, -2.760]}
  - {shape: {box: [0.552, 2.760, 0.4]}, pose: [4.416, -1.104]}
  - {shape: {box: [7.728, 0.552, 0.4]}, pose: [-0.828, -1.656]}
  - {shape: {box: [8.280, 0.552, 0.4]}, pose: [-0.552, -1.104]}
  - {shape: {box: [7.728, 0.552, 0.4]}, pose: [-0.828, -0.552]}
  - {shape: {box: [0.552, 2.760, 0.4]}, pose: [-4.416, 1.104]}
  - {shape: {box: [7.728, 0.552, 0.4]}, pose: [0.828, 0.552]}
  - {shape: {box: [8.280, 0.552, 0.4]}, pose: [0.552, 1.104]}
  - {shape: {box: [7.728, 0.552, 0.4]}, pose: [0.828, 1.656]}
  - {shape: {box: [0.552, 1.104, 0.4]}, pose: [4.416, 2.484]}
  - {shape: {box: [7.728, 0.552, 0.4]}, pose: [-0.828, 2.760]}
  - {shape: {box: [9.384, 0.552, 0.4]}, pose: [0.000, 3.312]}
