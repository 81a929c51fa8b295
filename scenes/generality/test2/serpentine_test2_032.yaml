# serpentine_test2_032: generality test2 problem of `regrasp scenes --family serpentine --set test2`.
# serpentine seed 2000032: agent_radius=0.100 corridor=1.30 cell=0.260 shape=stick aspect=2 object=0.117x0.059 corners=2 run=8
# Layout ('#' wall cell, '.' free):
#   ##############
#   #..###########
#   #............#
#   ###########..#
#   ############.#
#   ###########..#
#   #............#
#   #..###########
#   ##############
name: serpentine_test2_032
bounds: [-1.820, -1.170, 1.820, 1.170]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.170, -0.780]
object:
  shape: {box: [0.117, 0.059, 0.200]}
  start: [-1.170, -0.520]
goal: {center: [-1.430, 0.520], size: [0.156, 0.156]}
obstacles:
  - {shape: {box: [3.640, 0.260, 0.4]}, pose: [0.000, -1.040]}
  - {shape: {box: [0.260, 0.520, 0.4]}, pose: [-1.690, -0.650]}
  - {shape: {box: [2.860, 0.260, 0.4]}, pose: [0.390, -0.780]}
  - {shape: {box: [0.260, 1.300, 0.4]}, pose: [1.690, 0.000]}
  - {shape: {box: [2.860, 0.260, 0.4]}, pose: [-0.390, -0.260]}
  - {shape: {box: [3.120, 0.260, 0.4]}, pose: [-0.260, 0.000]}
  - {shape: {box: [2.860, 0.260, 0.4]}, pose: [-0.390, 0.260]}
  - {shape: {box: [0.260, 0.520, 0.4]}, pose: [-1.690, 0.650]}
  - {shape: {box: [2.860, 0.260, 0.4]}, pose: [0.390, 0.780]}
  - {shape: {box: [3.640, 0.260, 0.4]}, pose: [0.000, 1.040]}
