# yawed-serpentine_test2_010: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 90deg, 116 yaw step(s) of 2.5 deg (grid 0.020 m, 908517 nodes expanded)
# needs a turn: the goal yaw -0.278 rad is 1.933 rad from the start yaw 1.655 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000017: agent_radius=0.190 corridor=1.33 cell=0.505 shape=cylinder object=0.242x0.242 corners=6 run=8 yaw=1.655 goal_yaw=-0.278 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   #..###########
#   #............#
#   ###########..#
#   ############.#
#   ###########..#
#   #............#
#   #..###########
#   #.############
#   #..###########
#   #............#
#   ###########..#
#   ############.#
#   ###########..#
#   #............#
#   #..###########
#   ##############
name: yawed-serpentine_test2_010
bounds: [-3.535, -4.293, 3.535, 4.293]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-2.777, -3.030]
object:
  shape: {cylinder: [0.121, 0.200]}
  start: [-2.272, -3.030, 1.655]
goal: {center: [-2.777, 3.030], size: [0.303, 0.303], yaw: -0.278, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.070, 0.505, 0.4]}, pose: [0.000, -4.040]}
  - {shape: {box: [0.505, 1.010, 0.4]}, pose: [-3.283, -3.283]}
  - {shape: {box: [5.555, 0.505, 0.4]}, pose: [0.758, -3.535]}
  - {shape: {box: [0.505, 2.525, 0.4]}, pose: [3.282, -2.020]}
  - {shape: {box: [5.555, 0.505, 0.4]}, pose: [-0.758, -2.525]}
  - {shape: {box: [6.060, 0.505, 0.4]}, pose: [-0.505, -2.020]}
  - {shape: {box: [5.555, 0.505, 0.4]}, pose: [-0.758, -1.515]}
  - {shape: {box: [0.505, 2.525, 0.4]}, pose: [-3.283, 0.000]}
  - {shape: {box: [5.555, 0.505, 0.4]}, pose: [0.758, -0.505]}
  - {shape: {box: [6.060, 0.505, 0.4]}, pose: [0.505, 0.000]}
  - {shape: {box: [5.555, 0.505, 0.4]}, pose: [0.758, 0.505]}
  - {shape: {box: [0.505, 2.525, 0.4]}, pose: [3.282, 2.020]}
  - {shape: {box: [5.555, 0.505, 0.4]}, pose: [-0.758, 1.515]}
  - {shape: {box: [6.060, 0.505, 0.4]}, pose: [-0.505, 2.020]}
  - {shape: {box: [5.555, 0.505, 0.4]}, pose: [-0.758, 2.525]}
  - {shape: {box: [0.505, 1.010, 0.4]}, pose: [-3.283, 3.282]}
  - {shape: {box: [5.555, 0.505, 0.4]}, pose: [0.758, 3.535]}
  - {shape: {box: [7.070, 0.505, 0.4]}, pose: [0.000, 4.040]}
