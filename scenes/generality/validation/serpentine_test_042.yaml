# serpentine_test_042: generality test problem of `regrasp scenes --family serpentine --set test`.
# serpentine seed 1000042: agent_radius=0.240 corridor=1.47 cell=0.706 shape=stick aspect=4 object=0.095x0.381 corners=5 run=4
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
name: serpentine_test_042
bounds: [-3.883, -5.648, 3.883, 5.648]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.118, -4.589]
object:
  shape: {box: [0.095, 0.381, 0.200]}
  start: [-2.118, -3.883]
goal: {center: [2.118, 4.589], size: [0.424, 0.424]}
obstacles:
  - {shape: {box: [7.766, 0.706, 0.4]}, pose: [0.000, -5.295]}
  - {shape: {box: [0.706, 1.412, 0.4]}, pose: [-3.530, -4.236]}
  - {shape: {box: [5.648, 0.706, 0.4]}, pose: [1.059, -4.589]}
  - {shape: {box: [1.412, 3.530, 0.4]}, pose: [3.177, -2.471]}
  - {shape: {box: [4.942, 0.706, 0.4]}, pose: [-1.412, -3.177]}
  - {shape: {box: [5.648, 0.706, 0.4]}, pose: [-1.059, -2.471]}
  - {shape: {box: [4.942, 0.706, 0.4]}, pose: [-1.412, -1.765]}
  - {shape: {box: [0.706, 3.530, 0.4]}, pose: [-3.530, 0.353]}
  - {shape: {box: [5.648, 0.706, 0.4]}, pose: [1.059, -0.353]}
  - {shape: {box: [6.354, 0.706, 0.4]}, pose: [0.706, 0.353]}
  - {shape: {box: [5.648, 0.706, 0.4]}, pose: [1.059, 1.059]}
  - {shape: {box: [1.412, 2.118, 0.4]}, pose: [3.177, 2.471]}
  - {shape: {box: [4.942, 0.706, 0.4]}, pose: [-1.412, 2.471]}
  - {shape: {box: [5.648, 2.118, 0.4]}, pose: [-1.059, 3.883]}
  - {shape: {box: [0.706, 1.412, 0.4]}, pose: [3.530, 4.236]}
  - {shape: {box: [7.766, 0.706, 0.4]}, pose: [0.000, 5.295]}
