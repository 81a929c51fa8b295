# serpentine_dev_020: generality dev problem of `regrasp scenes --family serpentine --set dev`.
# serpentine seed 20: agent_radius=0.230 corridor=1.22 cell=0.561 shape=cylinder object=0.252x0.252 corners=5 run=5
# Layout ('#' wall cell, '.' free):
#   ############
#   #########..#
#   #########..#
#   #########.##
#   ########..##
#   #.........##
#   #..#########
#   #.##########
#   #..#########
#   #.........##
#   ########..##
#   #########.##
#   ########..##
#   #.........##
#   #..#########
#   ############
name: serpentine_dev_020
bounds: [-3.366, -4.488, 3.366, 4.488]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.525, -3.647]
object:
  shape: {cylinder: [0.126, 0.200]}
  start: [-1.964, -3.086]
goal: {center: [1.963, 3.647], size: [0.337, 0.337]}
obstacles:
  - {shape: {box: [6.732, 0.561, 0.4]}, pose: [0.000, -4.208]}
  - {shape: {box: [0.561, 1.122, 0.4]}, pose: [-3.086, -3.366]}
  - {shape: {box: [5.049, 0.561, 0.4]}, pose: [0.841, -3.647]}
  - {shape: {box: [1.122, 2.805, 0.4]}, pose: [2.805, -1.964]}
  - {shape: {box: [4.488, 0.561, 0.4]}, pose: [-1.122, -2.525]}
  - {shape: {box: [5.049, 0.561, 0.4]}, pose: [-0.842, -1.964]}
  - {shape: {box: [4.488, 0.561, 0.4]}, pose: [-1.122, -1.403]}
  - {shape: {box: [0.561, 2.805, 0.4]}, pose: [-3.086, 0.280]}
  - {shape: {box: [5.049, 0.561, 0.4]}, pose: [0.841, -0.280]}
  - {shape: {box: [5.610, 0.561, 0.4]}, pose: [0.561, 0.280]}
  - {shape: {box: [5.049, 0.561, 0.4]}, pose: [0.841, 0.841]}
  - {shape: {box: [1.122, 1.683, 0.4]}, pose: [2.805, 1.963]}
  - {shape: {box: [4.488, 0.561, 0.4]}, pose: [-1.122, 1.963]}
  - {shape: {box: [5.049, 1.683, 0.4]}, pose: [-0.842, 3.086]}
  - {shape: {box: [0.561, 1.122, 0.4]}, pose: [3.085, 3.366]}
  - {shape: {box: [6.732, 0.561, 0.4]}, pose: [0.000, 4.208]}
