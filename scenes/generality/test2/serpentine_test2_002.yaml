# serpentine_test2_002: generality test2 problem of `regrasp scenes --family serpentine --set test2`.
# serpentine seed 2000002: agent_radius=0.230 corridor=1.33 cell=0.612 shape=stick aspect=2 object=0.269x0.135 corners=2 run=5
# Layout ('#' wall cell, '.' free):
#   ###########
#   #..########
#   #.........#
#   ########..#
#   #########.#
#   ########..#
#   #.........#
#   #..########
#   ###########
name: serpentine_test2_002
bounds: [-3.366, -2.754, 3.366, 2.754]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.448, -1.224]
object:
  shape: {box: [0.269, 0.135, 0.200]}
  start: [-1.836, -1.224]
goal: {center: [-2.448, 1.224], size: [0.367, 0.367]}
obstacles:
  - {shape: {box: [6.732, 0.612, 0.4]}, pose: [0.000, -2.448]}
  - {shape: {box: [0.612, 1.224, 0.4]}, pose: [-3.060, -1.530]}
  - {shape: {box: [4.896, 0.612, 0.4]}, pose: [0.918, -1.836]}
  - {shape: {box: [0.612, 3.060, 0.4]}, pose: [3.060, 0.000]}
  - {shape: {box: [4.896, 0.612, 0.4]}, pose: [-0.918, -0.612]}
  - {shape: {box: [5.508, 0.612, 0.4]}, pose: [-0.612, 0.000]}
  - {shape: {box: [4.896, 0.612, 0.4]}, pose: [-0.918, 0.612]}
  - {shape: {box: [0.612, 1.224, 0.4]}, pose: [-3.060, 1.530]}
  - {shape: {box: [4.896, 0.612, 0.4]}, pose: [0.918, 1.836]}
  - {shape: {box: [6.732, 0.612, 0.4]}, pose: [0.000, 2.448]}
