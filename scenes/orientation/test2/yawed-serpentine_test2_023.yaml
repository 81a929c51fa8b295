# yawed-serpentine_test2_023: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 93 yaw step(s) of 2.5 deg (grid 0.020 m, 87462 nodes expanded)
# needs a turn: the goal yaw 1.778 rad is 1.695 rad from the start yaw 0.083 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000040: agent_radius=0.150 corridor=1.23 cell=0.369 shape=box object=0.236x0.236 corners=2 run=7 yaw=0.083 goal_yaw=1.778 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #############
#   #..##########
#   #...........#
#   ##########..#
#   ###########.#
#   ##########..#
#   #...........#
#   #..##########
#   #############
name: yawed-serpentine_test2_023
bounds: [-2.398, -1.660, 2.398, 1.660]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-1.476, -1.107]
object:
  shape: {box: [0.236, 0.236, 0.200]}
  start: [-1.476, -0.738, 0.083]
goal: {center: [-1.845, 0.738], size: [0.221, 0.221], yaw: 1.778, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.797, 0.369, 0.4]}, pose: [0.000, -1.476]}
  - {shape: {box: [0.369, 0.738, 0.4]}, pose: [-2.214, -0.922]}
  - {shape: {box: [3.690, 0.369, 0.4]}, pose: [0.554, -1.107]}
  - {shape: {box: [0.369, 1.845, 0.4]}, pose: [2.214, 0.000]}
  - {shape: {box: [3.690, 0.369, 0.4]}, pose: [-0.553, -0.369]}
  - {shape: {box: [4.059, 0.369, 0.4]}, pose: [-0.369, 0.000]}
  - {shape: {box: [3.690, 0.369, 0.4]}, pose: [-0.553, 0.369]}
  - {shape: {box: [0.369, 0.738, 0.4]}, pose: [-2.214, 0.923]}
  - {shape: {box: [3.690, 0.369, 0.4]}, pose: [0.554, 1.107]}
  - {shape: {box: [4.797, 0.369, 0.4]}, pose: [0.000, 1.476]}
