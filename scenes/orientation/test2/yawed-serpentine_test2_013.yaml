# yawed-serpentine_test2_013: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 270deg, 68 yaw step(s) of 2.5 deg (grid 0.020 m, 646954 nodes expanded)
# needs a turn: the goal yaw 2.434 rad is 2.543 rad from the start yaw -1.306 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000021: agent_radius=0.170 corridor=1.46 cell=0.496 shape=cylinder object=0.228x0.228 corners=3 run=8 yaw=-1.306 goal_yaw=2.434 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   #..############
#   #..############
#   ##.############
#   ##..###########
#   ##............#
#   ############..#
#   #############.#
#   ############..#
#   ##............#
#   ##..###########
#   ###############
name: yawed-serpentine_test2_013
bounds: [-3.720, -2.976, 3.720, 2.976]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-2.480, -2.232]
object:
  shape: {cylinder: [0.114, 0.200]}
  start: [-1.984, -1.736, -1.306]
goal: {center: [-2.480, 2.232], size: [0.298, 0.298], yaw: 2.434, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.440, 0.496, 0.4]}, pose: [0.000, -2.728]}
  - {shape: {box: [0.992, 0.992, 0.4]}, pose: [-3.224, -1.984]}
  - {shape: {box: [5.456, 0.496, 0.4]}, pose: [0.992, -2.232]}
  - {shape: {box: [0.496, 2.480, 0.4]}, pose: [3.472, -0.744]}
  - {shape: {box: [5.952, 0.496, 0.4]}, pose: [-0.744, -1.240]}
  - {shape: {box: [6.448, 0.496, 0.4]}, pose: [-0.496, -0.744]}
  - {shape: {box: [5.952, 0.496, 0.4]}, pose: [-0.744, -0.248]}
  - {shape: {box: [0.992, 1.488, 0.4]}, pose: [-3.224, 0.744]}
  - {shape: {box: [5.456, 0.496, 0.4]}, pose: [0.992, 0.744]}
  - {shape: {box: [5.952, 1.488, 0.4]}, pose: [0.744, 1.736]}
  - {shape: {box: [0.496, 0.992, 0.4]}, pose: [-3.472, 1.984]}
  - {shape: {box: [7.440, 0.496, 0.4]}, pose: [0.000, 2.728]}
