# yawed-serpentine_test3_002: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 0 yaw step(s) of 2.5 deg (grid 0.020 m, 820319 nodes expanded)
# needs a turn: no
# yawed-serpentine seed 3000005: agent_radius=0.180 corridor=1.35 cell=0.486 shape=stick aspect=4 object=0.061x0.243 corners=4 run=8 yaw=-2.340 goal_yaw=-2.431 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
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
name: yawed-serpentine_test3_002
bounds: [-3.402, -3.159, 3.402, 3.159]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-2.187, -2.430]
object:
  shape: {box: [0.061, 0.243, 0.200]}
  start: [-2.187, -1.944, -2.340]
goal: {center: [2.673, 1.944], size: [0.292, 0.292], yaw: -2.431, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.804, 0.486, 0.4]}, pose: [0.000, -2.916]}
  - {shape: {box: [0.486, 0.972, 0.4]}, pose: [-3.159, -2.187]}
  - {shape: {box: [5.346, 0.486, 0.4]}, pose: [0.729, -2.430]}
  - {shape: {box: [0.486, 2.430, 0.4]}, pose: [3.159, -0.972]}
  - {shape: {box: [5.346, 0.486, 0.4]}, pose: [-0.729, -1.458]}
  - {shape: {box: [5.832, 0.486, 0.4]}, pose: [-0.486, -0.972]}
  - {shape: {box: [5.346, 0.486, 0.4]}, pose: [-0.729, -0.486]}
  - {shape: {box: [0.486, 2.430, 0.4]}, pose: [-3.159, 0.972]}
  - {shape: {box: [5.346, 0.486, 0.4]}, pose: [0.729, 0.486]}
  - {shape: {box: [5.832, 0.486, 0.4]}, pose: [0.486, 0.972]}
  - {shape: {box: [5.346, 0.486, 0.4]}, pose: [0.729, 1.458]}
  - {shape: {box: [0.486, 0.972, 0.4]}, pose: [3.159, 2.187]}
  - {shape: {box: [5.346, 0.486, 0.4]}, pose: [-0.729, 2.430]}
  - {shape: {box: [6.804, 0.486, 0.4]}, pose: [0.000, 2.916]}
