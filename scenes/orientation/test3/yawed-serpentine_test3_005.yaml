# yawed-serpentine_test3_005: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.25, 80 yaw step(s) of 2.5 deg (grid 0.020 m, 1694664 nodes expanded)
# needs a turn: the goal yaw 0.309 rad is 3.055 rad from the start yaw -2.746 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000009: agent_radius=0.220 corridor=1.20 cell=0.528 shape=stick aspect=5 object=0.054x0.269 corners=4 run=9 yaw=-2.746 goal_yaw=0.309 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   ############..#
#   #.............#
#   #..############
#   #.#############
#   #..############
#   #.............#
#   ############..#
#   #############.#
#   ############..#
#   #.............#
#   #..############
#   ###############
name: yawed-serpentine_test3_005
bounds: [-3.960, -3.432, 3.960, 3.432]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-2.640, -2.640]
object:
  shape: {box: [0.054, 0.269, 0.200]}
  start: [-2.640, -2.112, -2.746]
goal: {center: [3.168, 2.112], size: [0.317, 0.317], yaw: 0.309, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.920, 0.528, 0.4]}, pose: [0.000, -3.168]}
  - {shape: {box: [0.528, 1.056, 0.4]}, pose: [-3.696, -2.376]}
  - {shape: {box: [6.336, 0.528, 0.4]}, pose: [0.792, -2.640]}
  - {shape: {box: [0.528, 2.640, 0.4]}, pose: [3.696, -1.056]}
  - {shape: {box: [6.336, 0.528, 0.4]}, pose: [-0.792, -1.584]}
  - {shape: {box: [6.864, 0.528, 0.4]}, pose: [-0.528, -1.056]}
  - {shape: {box: [6.336, 0.528, 0.4]}, pose: [-0.792, -0.528]}
  - {shape: {box: [0.528, 2.640, 0.4]}, pose: [-3.696, 1.056]}
  - {shape: {box: [6.336, 0.528, 0.4]}, pose: [0.792, 0.528]}
  - {shape: {box: [6.864, 0.528, 0.4]}, pose: [0.528, 1.056]}
  - {shape: {box: [6.336, 0.528, 0.4]}, pose: [0.792, 1.584]}
  - {shape: {box: [0.528, 1.056, 0.4]}, pose: [3.696, 2.376]}
  - {shape: {box: [6.336, 0.528, 0.4]}, pose: [-0.792, 2.640]}
  - {shape: {box: [7.920, 0.528, 0.4]}, pose: [0.000, 3.168]}
