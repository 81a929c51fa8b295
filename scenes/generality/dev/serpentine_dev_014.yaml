# serpentine_dev_014: generality dev problem of `regrasp scenes --family serpentine --set dev`.
# serpentine seed 14: agent_radius=0.230 corridor=1.49 cell=0.685 shape=ell object=0.281x0.281 corners=5 run=4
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
name: serpentine_dev_014
bounds: [-3.768, -5.480, 3.768, 5.480]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.055, -4.453]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.468333}}
  start: [-2.055, -3.768]
goal: {center: [2.055, 4.453], size: [0.411, 0.411]}
obstacles:
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [0.000, -5.138]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [-3.425, -4.110]}
  - {shape: {box: [5.480, 0.685, 0.4]}, pose: [1.027, -4.453]}
  - {shape: {box: [1.370, 3.425, 0.4]}, pose: [3.083, -2.397]}
  - {shape: {box: [4.795, 0.685, 0.4]}, pose: [-1.370, -3.083]}
  - {shape: {box: [5.480, 0.685, 0.4]}, pose: [-1.027, -2.397]}
  - {shape: {box: [4.795, 0.685, 0.4]}, pose: [-1.370, -1.713]}
  - {shape: {box: [0.685, 3.425, 0.4]}, pose: [-3.425, 0.343]}
  - {shape: {box: [5.480, 0.685, 0.4]}, pose: [1.027, -0.343]}
  - {shape: {box: [6.165, 0.685, 0.4]}, pose: [0.685, 0.343]}
  - {shape: {box: [5.480, 0.685, 0.4]}, pose: [1.027, 1.027]}
  - {shape: {box: [1.370, 2.055, 0.4]}, pose: [3.083, 2.397]}
  - {shape: {box: [4.795, 0.685, 0.4]}, pose: [-1.370, 2.397]}
  - {shape: {box: [5.480, 2.055, 0.4]}, pose: [-1.027, 3.768]}
  - {shape: {box: [0.685, 1.370, 0.4]}, pose: [3.425, 4.110]}
  - {shape: {box: [7.535, 0.685, 0.4]}, pose: [0.000, 5.138]}
