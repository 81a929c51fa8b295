# yawed-staircase_test2_018: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part2 side+y +0.00, 49 yaw step(s) of 2.5 deg (grid 0.020 m, 176345 nodes expanded)
# needs a turn: the goal yaw 1.518 rad is 1.082 rad from the start yaw 2.600 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000024: agent_radius=0.130 corridor=1.42 cell=0.369 shape=ell object=0.159x0.159 corners=2 run=3 yaw=2.600 goal_yaw=1.518 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   ############..#
#   #######.......#
#   #######..######
#   #######.#######
#   #######.#######
#   #######.#######
#   ######..#######
#   #.......#######
#   #..############
#   ###############
name: yawed-staircase_test2_018
bounds: [-2.768, -2.030, 2.768, 2.030]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-1.845, -1.476]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.265}}
  start: [-1.845, -1.107, 2.600]
goal: {center: [2.214, 1.107], size: [0.221, 0.221], yaw: 1.518, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.535, 0.369, 0.4]}, pose: [0.000, -1.845]}
  - {shape: {box: [0.369, 0.738, 0.4]}, pose: [-2.583, -1.292]}
  - {shape: {box: [4.428, 0.369, 0.4]}, pose: [0.553, -1.476]}
  - {shape: {box: [2.583, 1.845, 0.4]}, pose: [1.476, -0.369]}
  - {shape: {box: [2.214, 0.369, 0.4]}, pose: [-1.661, -0.738]}
  - {shape: {box: [2.583, 1.845, 0.4]}, pose: [-1.476, 0.369]}
  - {shape: {box: [2.214, 0.369, 0.4]}, pose: [1.660, 0.738]}
  - {shape: {box: [0.369, 0.738, 0.4]}, pose: [2.583, 1.291]}
  - {shape: {box: [4.428, 0.369, 0.4]}, pose: [-0.554, 1.476]}
  - {shape: {box: [5.535, 0.369, 0.4]}, pose: [0.000, 1.845]}
