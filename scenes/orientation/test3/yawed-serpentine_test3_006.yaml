# yawed-serpentine_test3_006: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 142 yaw step(s) of 2.5 deg (grid 0.020 m, 1025449 nodes expanded)
# needs a turn: the goal yaw -0.490 rad is 1.450 rad from the start yaw -1.940 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000010: agent_radius=0.200 corridor=1.19 cell=0.476 shape=stick aspect=3 object=0.209x0.070 corners=10 run=7 yaw=-1.940 goal_yaw=-0.490 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #############
#   #..##########
#   #...........#
#   ##########..#
#   ###########.#
#   ##########..#
#   #...........#
#   #..##########
#   #.###########
#   #..##########
#   #...........#
#   ##########..#
#   ###########.#
#   ##########..#
#   #...........#
#   #..##########
#   #.###########
#   #..##########
#   #...........#
#   ##########..#
#   ###########.#
#   ##########..#
#   #...........#
#   #..##########
#   #############
name: yawed-serpentine_test3_006
bounds: [-3.094, -5.950, 3.094, 5.950]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-2.380, -4.760]
object:
  shape: {box: [0.209, 0.070, 0.200]}
  start: [-1.904, -4.760, -1.940]
goal: {center: [-2.380, 4.760], size: [0.286, 0.286], yaw: -0.490, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.188, 0.476, 0.4]}, pose: [0.000, -5.712]}
  - {shape: {box: [0.476, 0.952, 0.4]}, pose: [-2.856, -4.998]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [0.714, -5.236]}
  - {shape: {box: [0.476, 2.380, 0.4]}, pose: [2.856, -3.808]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [-0.714, -4.284]}
  - {shape: {box: [5.236, 0.476, 0.4]}, pose: [-0.476, -3.808]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [-0.714, -3.332]}
  - {shape: {box: [0.476, 2.380, 0.4]}, pose: [-2.856, -1.904]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [0.714, -2.380]}
  - {shape: {box: [5.236, 0.476, 0.4]}, pose: [0.476, -1.904]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [0.714, -1.428]}
  - {shape: {box: [0.476, 2.380, 0.4]}, pose: [2.856, 0.000]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [-0.714, -0.476]}
  - {shape: {box: [5.236, 0.476, 0.4]}, pose: [-0.476, 0.000]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [-0.714, 0.476]}
  - {shape: {box: [0.476, 2.380, 0.4]}, pose: [-2.856, 1.904]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [0.714, 1.428]}
  - {shape: {box: [5.236, 0.476, 0.4]}, pose: [0.476, 1.904]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [0.714, 2.380]}
  - {shape: {box: [0.476, 2.380, 0.4]}, pose: [2.856, 3.808]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [-0.714, 3.332]}
  - {shape: {box: [5.236, 0.476, 0.4]}, pose: [-0.476, 3.808]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [-0.714, 4.284]}
  - {shape: {box: [0.476, 0.952, 0.4]}, pose: [-2.856, 4.998]}
  - {shape: {box: [4.760, 0.476, 0.4]}, pose: [0.714, 5.236]}
  - {shape: {box: [6.188, 0.476, 0.4]}, pose: [0.000, 5.712]}
