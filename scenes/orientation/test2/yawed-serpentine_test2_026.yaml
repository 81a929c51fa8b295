# yawed-serpentine_test2_026: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 43 yaw step(s) of 2.5 deg (grid 0.020 m, 1729242 nodes expanded)
# needs a turn: the goal yaw -3.009 rad is 0.816 rad from the start yaw -2.193 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000043: agent_radius=0.200 corridor=1.23 cell=0.492 shape=stick aspect=3 object=0.069x0.207 corners=12 run=8 yaw=-2.193 goal_yaw=-3.009 yaw_tolerance=0.200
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
#   #.############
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
name: yawed-serpentine_test2_026
bounds: [-3.444, -7.134, 3.444, 7.134]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-2.706, -5.904]
object:
  shape: {box: [0.069, 0.207, 0.200]}
  start: [-2.214, -5.904, -2.193]
goal: {center: [2.706, 5.904], size: [0.295, 0.295], yaw: -3.009, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.888, 0.492, 0.4]}, pose: [0.000, -6.888]}
  - {shape: {box: [0.492, 0.984, 0.4]}, pose: [-3.198, -6.150]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [0.738, -6.396]}
  - {shape: {box: [0.492, 2.460, 0.4]}, pose: [3.198, -4.920]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [-0.738, -5.412]}
  - {shape: {box: [5.904, 0.492, 0.4]}, pose: [-0.492, -4.920]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [-0.738, -4.428]}
  - {shape: {box: [0.492, 2.460, 0.4]}, pose: [-3.198, -2.952]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [0.738, -3.444]}
  - {shape: {box: [5.904, 0.492, 0.4]}, pose: [0.492, -2.952]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [0.738, -2.460]}
  - {shape: {box: [0.492, 2.460, 0.4]}, pose: [3.198, -0.984]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [-0.738, -1.476]}
  - {shape: {box: [5.904, 0.492, 0.4]}, pose: [-0.492, -0.984]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [-0.738, -0.492]}
  - {shape: {box: [0.492, 2.460, 0.4]}, pose: [-3.198, 0.984]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [0.738, 0.492]}
  - {shape: {box: [5.904, 0.492, 0.4]}, pose: [0.492, 0.984]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [0.738, 1.476]}
  - {shape: {box: [0.492, 2.460, 0.4]}, pose: [3.198, 2.952]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [-0.738, 2.460]}
  - {shape: {box: [5.904, 0.492, 0.4]}, pose: [-0.492, 2.952]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [-0.738, 3.444]}
  - {shape: {box: [0.492, 2.460, 0.4]}, pose: [-3.198, 4.920]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [0.738, 4.428]}
  - {shape: {box: [5.904, 0.492, 0.4]}, pose: [0.492, 4.920]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [0.738, 5.412]}
  - {shape: {box: [0.492, 0.984, 0.4]}, pose: [3.198, 6.150]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [-0.738, 6.396]}
  - {shape: {box: [6.888, 0.492, 0.4]}, pose: [0.000, 6.888]}
