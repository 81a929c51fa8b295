# yawed-serpentine_test2_012: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.00, 140 yaw step(s) of 2.5 deg (grid 0.020 m, 757399 nodes expanded)
# needs a turn: the goal yaw 1.807 rad is 0.700 rad from the start yaw 2.507 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000020: agent_radius=0.210 corridor=1.17 cell=0.491 shape=stick aspect=5 object=0.061x0.304 corners=8 run=11 yaw=2.507 goal_yaw=1.807 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #################
#   ##############..#
#   #...............#
#   #..##############
#   #.###############
#   #..##############
#   #...............#
#   ##############..#
#   ###############.#
#   ##############..#
#   #...............#
#   #..##############
#   #.###############
#   #..##############
#   #...............#
#   ##############..#
#   ###############.#
#   ##############..#
#   #...............#
#   #..##############
#   #################
name: yawed-serpentine_test2_012
bounds: [-4.173, -5.155, 4.173, 5.155]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-3.437, -3.928]
object:
  shape: {box: [0.061, 0.304, 0.200]}
  start: [-2.946, -3.928, 2.507]
goal: {center: [3.437, 3.928], size: [0.295, 0.295], yaw: 1.807, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.347, 0.491, 0.4]}, pose: [0.000, -4.910]}
  - {shape: {box: [0.491, 0.982, 0.4]}, pose: [-3.928, -4.173]}
  - {shape: {box: [6.874, 0.491, 0.4]}, pose: [0.737, -4.419]}
  - {shape: {box: [0.491, 2.455, 0.4]}, pose: [3.928, -2.946]}
  - {shape: {box: [6.874, 0.491, 0.4]}, pose: [-0.736, -3.437]}
  - {shape: {box: [7.365, 0.491, 0.4]}, pose: [-0.491, -2.946]}
  - {shape: {box: [6.874, 0.491, 0.4]}, pose: [-0.736, -2.455]}
  - {shape: {box: [0.491, 2.455, 0.4]}, pose: [-3.928, -0.982]}
  - {shape: {box: [6.874, 0.491, 0.4]}, pose: [0.737, -1.473]}
  - {shape: {box: [7.365, 0.491, 0.4]}, pose: [0.491, -0.982]}
  - {shape: {box: [6.874, 0.491, 0.4]}, pose: [0.737, -0.491]}
  - {shape: {box: [0.491, 2.455, 0.4]}, pose: [3.928, 0.982]}
  - {shape: {box: [6.874, 0.491, 0.4]}, pose: [-0.736, 0.491]}
  - {shape: {box: [7.365, 0.491, 0.4]}, pose: [-0.491, 0.982]}
  - {shape: {box: [6.874, 0.491, 0.4]}, pose: [-0.736, 1.473]}
  - {shape: {box: [0.491, 2.455, 0.4]}, pose: [-3.928, 2.946]}
  - {shape: {box: [6.874, 0.491, 0.4]}, pose: [0.737, 2.455]}
  - {shape: {box: [7.365, 0.491, 0.4]}, pose: [0.491, 2.946]}
  - {shape: {box: [6.874, 0.491, 0.4]}, pose: [0.737, 3.437]}
  - {shape: {box: [0.491, 0.982, 0.4]}, pose: [3.928, 4.174]}
  - {shape: {box: [6.874, 0.491, 0.4]}, pose: [-0.736, 4.419]}
  - {shape: {box: [8.347, 0.491, 0.4]}, pose: [0.000, 4.910]}
