# yawed-serpentine_test_013: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 427029 nodes expanded)
# needs a turn: no
# yawed-serpentine seed 1000017: agent_radius=0.170 corridor=1.48 cell=0.503 shape=stick aspect=2 object=0.307x0.154 corners=2 run=8 yaw=-0.498 goal_yaw=-0.434 yaw_tolerance=0.200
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
name: yawed-serpentine_test_013
bounds: [-3.521, -2.264, 3.521, 2.264]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-2.263, -1.509]
object:
  shape: {box: [0.307, 0.154, 0.200]}
  start: [-2.263, -1.006, -0.498]
goal: {center: [-2.766, 1.006], size: [0.302, 0.302], yaw: -0.434, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.042, 0.503, 0.4]}, pose: [0.000, -2.012]}
  - {shape: {box: [0.503, 1.006, 0.4]}, pose: [-3.269, -1.258]}
  - {shape: {box: [5.533, 0.503, 0.4]}, pose: [0.755, -1.509]}
  - {shape: {box: [0.503, 2.515, 0.4]}, pose: [3.269, 0.000]}
  - {shape: {box: [5.533, 0.503, 0.4]}, pose: [-0.754, -0.503]}
  - {shape: {box: [6.036, 0.503, 0.4]}, pose: [-0.503, 0.000]}
  - {shape: {box: [5.533, 0.503, 0.4]}, pose: [-0.754, 0.503]}
  - {shape: {box: [0.503, 1.006, 0.4]}, pose: [-3.269, 1.257]}
  - {shape: {box: [5.533, 0.503, 0.4]}, pose: [0.755, 1.509]}
  - {shape: {box: [7.042, 0.503, 0.4]}, pose: [0.000, 2.012]}
