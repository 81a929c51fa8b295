# serpentine_dev_019: generality dev problem of `regrasp scenes --family serpentine --set dev`.
# serpentine seed 19: agent_radius=0.230 corridor=1.20 cell=0.552 shape=ell object=0.320x0.320 corners=6 run=6
# Layout ('#' wall cell, '.' free):
#   ############
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   #.##########
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   ############
name: serpentine_dev_019
bounds: [-3.312, -4.692, 3.312, 4.692]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.484, -3.864]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.533333}}
  start: [-1.932, -3.312]
goal: {center: [-2.484, 3.312], size: [0.331, 0.331]}
obstacles:
  - {shape: {box: [6.624, 0.552, 0.4]}, pose: [0.000, -4.416]}
  - {shape: {box: [0.552, 1.104, 0.4]}, pose: [-3.036, -3.588]}
  - {shape: {box: [4.968, 0.552, 0.4]}, pose: [0.828, -3.864]}
  - {shape: {box: [0.552, 2.760, 0.4]}, pose: [3.036, -2.208]}
  - {shape: {box: [4.968, 0.552, 0.4]}, pose: [-0.828, -2.760]}
  - {shape: {box: [5.520, 0.552, 0.4]}, pose: [-0.552, -2.208]}
  - {shape: {box: [4.968, 0.552, 0.4]}, pose: [-0.828, -1.656]}
  - {shape: {box: [0.552, 2.760, 0.4]}, pose: [-3.036, 0.000]}
  - {shape: {box: [4.968, 0.552, 0.4]}, pose: [0.828, -0.552]}
  - {shape: {box: [5.520, 0.552, 0.4]}, pose: [0.552, 0.000]}
  - {shape: {box: [4.968, 0.552, 0.4]}, pose: [0.828, 0.552]}
  - {shape: {box: [0.552, 2.760, 0.4]}, pose: [3.036, 2.208]}
  - {shape: {box: [4.968, 0.552, 0.4]}, pose: [-0.828, 1.656]}
  - {shape: {box: [5.520, 0.552, 0.4]}, pose: [-0.552, 2.208]}
  - {shape: {box: [4.968, 0.552, 0.4]}, pose: [-0.828, 2.760]}
  - {shape: {box: [0.552, 1.104, 0.4]}, pose: [-3.036, 3.588]}
  - {shape: {box: [4.968, 0.552, 0.4]}, pose: [0.828, 3.864]}
  - {shape: {box: [6.624, 0.552, 0.4]}, pose: [0.000, 4.416]}
