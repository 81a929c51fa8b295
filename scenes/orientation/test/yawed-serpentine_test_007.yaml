# yawed-serpentine_test_007: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 11 yaw step(s) of 2.5 deg (grid 0.020 m, 426312 nodes expanded)
# needs a turn: the goal yaw 0.070 rad is 0.587 rad from the start yaw -0.517 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000008: agent_radius=0.120 corridor=1.33 cell=0.319 shape=stick aspect=5 object=0.191x0.038 corners=7 run=7 yaw=-0.517 goal_yaw=0.070 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   #..###########
#   #..###########
#   ##.###########
#   ##..##########
#   ##...........#
#   ###########..#
#   ############.#
#   ###########..#
#   ##...........#
#   ##..##########
#   ##.###########
#   ##..##########
#   ##...........#
#   ###########..#
#   ############.#
#   ###########..#
#   ##...........#
#   ##..##########
#   ##############
name: yawed-serpentine_test_007
bounds: [-2.233, -3.190, 2.233, 3.190]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.436, -2.393]
object:
  shape: {box: [0.191, 0.038, 0.200]}
  start: [-1.117, -2.393, -0.517]
goal: {center: [-1.436, 2.712], size: [0.191, 0.191], yaw: 0.070, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.466, 0.319, 0.4]}, pose: [0.000, -3.030]}
  - {shape: {box: [0.638, 0.638, 0.4]}, pose: [-1.914, -2.552]}
  - {shape: {box: [3.190, 0.319, 0.4]}, pose: [0.638, -2.712]}
  - {shape: {box: [0.319, 1.595, 0.4]}, pose: [2.073, -1.754]}
  - {shape: {box: [3.509, 0.319, 0.4]}, pose: [-0.479, -2.074]}
  - {shape: {box: [3.828, 0.319, 0.4]}, pose: [-0.319, -1.754]}
  - {shape: {box: [3.509, 0.319, 0.4]}, pose: [-0.479, -1.435]}
  - {shape: {box: [0.638, 1.595, 0.4]}, pose: [-1.914, -0.478]}
  - {shape: {box: [3.190, 0.319, 0.4]}, pose: [0.638, -0.797]}
  - {shape: {box: [3.509, 0.319, 0.4]}, pose: [0.478, -0.478]}
  - {shape: {box: [3.190, 0.319, 0.4]}, pose: [0.638, -0.159]}
  - {shape: {box: [0.319, 1.595, 0.4]}, pose: [2.073, 0.798]}
  - {shape: {box: [3.509, 0.319, 0.4]}, pose: [-0.479, 0.478]}
  - {shape: {box: [3.828, 0.319, 0.4]}, pose: [-0.319, 0.798]}
  - {shape: {box: [3.509, 0.319, 0.4]}, pose: [-0.479, 1.116]}
  - {shape: {box: [0.638, 0.957, 0.4]}, pose: [-1.914, 1.754]}
  - {shape: {box: [3.190, 0.319, 0.4]}, pose: [0.638, 1.754]}
  - {shape: {box: [3.509, 0.957, 0.4]}, pose: [0.478, 2.393]}
  - {shape: {box: [0.319, 0.638, 0.4]}, pose: [-2.074, 2.552]}
  - {shape: {box: [4.466, 0.319, 0.4]}, pose: [0.000, 3.031]}
