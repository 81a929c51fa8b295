# serpentine_test_028: generality test problem of `regrasp scenes --family serpentine --set test`.
# serpentine seed 1000028: agent_radius=0.110 corridor=1.29 cell=0.284 shape=stick aspect=4 object=0.041x0.165 corners=5 run=4
# Layout ('#' wall cell, '.' free):
#   ###########
#   ########..#
#   ########..#
#   ########.##
#   #######..##
#   #........##
#   #..########
#   #.#########
#   #..########
#   #........##
#   #######..##
#   ########.##
#   #######..##
#   #........##
#   #..########
#   ###########
name: serpentine_test_028
bounds: [-1.562, -2.272, 1.562, 2.272]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.136, -1.562]
object:
  shape: {box: [0.041, 0.165, 0.200]}
  start: [-0.852, -1.562]
goal: {center: [0.852, 1.846], size: [0.170, 0.170]}
obstacles:
  - {shape: {box: [3.124, 0.284, 0.4]}, pose: [0.000, -2.130]}
  - {shape: {box: [0.284, 0.568, 0.4]}, pose: [-1.420, -1.704]}
  - {shape: {box: [2.272, 0.284, 0.4]}, pose: [0.426, -1.846]}
  - {shape: {box: [0.568, 1.420, 0.4]}, pose: [1.278, -0.994]}
  - {shape: {box: [1.988, 0.284, 0.4]}, pose: [-0.568, -1.278]}
  - {shape: {box: [2.272, 0.284, 0.4]}, pose: [-0.426, -0.994]}
  - {shape: {box: [1.988, 0.284, 0.4]}, pose: [-0.568, -0.710]}
  - {shape: {box: [0.284, 1.420, 0.4]}, pose: [-1.420, 0.142]}
  - {shape: {box: [2.272, 0.284, 0.4]}, pose: [0.426, -0.142]}
  - {shape: {box: [2.556, 0.284, 0.4]}, pose: [0.284, 0.142]}
  - {shape: {box: [2.272, 0.284, 0.4]}, pose: [0.426, 0.426]}
  - {shape: {box: [0.568, 0.852, 0.4]}, pose: [1.278, 0.994]}
  - {shape: {box: [1.988, 0.284, 0.4]}, pose: [-0.568, 0.994]}
  - {shape: {box: [2.272, 0.852, 0.4]}, pose: [-0.426, 1.562]}
  - {shape: {box: [0.284, 0.568, 0.4]}, pose: [1.420, 1.704]}
  - {shape: {box: [3.124, 0.284, 0.4]}, pose: [0.000, 2.130]}
