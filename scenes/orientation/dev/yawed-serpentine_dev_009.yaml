# yawed-serpentine_dev_009: orientation dev problem of `regrasp scenes --family yawed-serpentine --set dev` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 65 yaw step(s) of 2.5 deg (grid 0.020 m, 585241 nodes expanded)
# needs a turn: the goal yaw -0.627 rad is 0.735 rad from the start yaw -1.362 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 15: agent_radius=0.220 corridor=1.46 cell=0.642 shape=box object=0.385x0.385 corners=3 run=7 yaw=-1.362 goal_yaw=-0.627 yaw_tolerance=0.200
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
#   ##############
name: yawed-serpentine_dev_009
bounds: [-4.494, -3.852, 4.494, 3.852]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-2.247, -2.889]
object:
  shape: {box: [0.385, 0.385, 0.200]}
  start: [-2.247, -2.247, -1.362]
goal: {center: [-2.889, 2.889], size: [0.385, 0.385], yaw: -0.627, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.988, 0.642, 0.4]}, pose: [0.000, -3.531]}
  - {shape: {box: [1.284, 1.284, 0.4]}, pose: [-3.852, -2.568]}
  - {shape: {box: [6.420, 0.642, 0.4]}, pose: [1.284, -2.889]}
  - {shape: {box: [0.642, 3.210, 0.4]}, pose: [4.173, -0.963]}
  - {shape: {box: [7.062, 0.642, 0.4]}, pose: [-0.963, -1.605]}
  - {shape: {box: [7.704, 0.642, 0.4]}, pose: [-0.642, -0.963]}
  - {shape: {box: [7.062, 0.642, 0.4]}, pose: [-0.963, -0.321]}
  - {shape: {box: [1.284, 1.926, 0.4]}, pose: [-3.852, 0.963]}
  - {shape: {box: [6.420, 0.642, 0.4]}, pose: [1.284, 0.963]}
  - {shape: {box: [7.062, 1.926, 0.4]}, pose: [0.963, 2.247]}
  - {shape: {box: [0.642, 1.284, 0.4]}, pose: [-4.173, 2.568]}
  - {shape: {box: [8.988, 0.642, 0.4]}, pose: [0.000, 3.531]}
