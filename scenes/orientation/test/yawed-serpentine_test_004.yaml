# yawed-serpentine_test_004: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 202 yaw step(s) of 2.5 deg (grid 0.020 m, 844111 nodes expanded)
# needs a turn: the goal yaw 0.494 rad is 3.036 rad from the start yaw -2.753 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000005: agent_radius=0.160 corridor=1.32 cell=0.422 shape=box object=0.186x0.186 corners=10 run=8 yaw=-2.753 goal_yaw=0.494 yaw_tolerance=0.200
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
#   #.############
#   #..###########
#   #............#
#   ###########..#
#   ############.#
#   ###########..#
#   #............#
#   #..###########
#   ##############
name: yawed-serpentine_test_004
bounds: [-2.954, -5.275, 2.954, 5.275]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-2.321, -4.220]
object:
  shape: {box: [0.186, 0.186, 0.200]}
  start: [-1.899, -4.220, -2.753]
goal: {center: [-2.321, 4.220], size: [0.253, 0.253], yaw: 0.494, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.908, 0.422, 0.4]}, pose: [0.000, -5.064]}
  - {shape: {box: [0.422, 0.844, 0.4]}, pose: [-2.743, -4.431]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [0.633, -4.642]}
  - {shape: {box: [0.422, 2.110, 0.4]}, pose: [2.743, -3.376]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [-0.633, -3.798]}
  - {shape: {box: [5.064, 0.422, 0.4]}, pose: [-0.422, -3.376]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [-0.633, -2.954]}
  - {shape: {box: [0.422, 2.110, 0.4]}, pose: [-2.743, -1.688]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [0.633, -2.110]}
  - {shape: {box: [5.064, 0.422, 0.4]}, pose: [0.422, -1.688]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [0.633, -1.266]}
  - {shape: {box: [0.422, 2.110, 0.4]}, pose: [2.743, 0.000]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [-0.633, -0.422]}
  - {shape: {box: [5.064, 0.422, 0.4]}, pose: [-0.422, 0.000]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [-0.633, 0.422]}
  - {shape: {box: [0.422, 2.110, 0.4]}, pose: [-2.743, 1.688]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [0.633, 1.266]}
  - {shape: {box: [5.064, 0.422, 0.4]}, pose: [0.422, 1.688]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [0.633, 2.110]}
  - {shape: {box: [0.422, 2.110, 0.4]}, pose: [2.743, 3.376]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [-0.633, 2.954]}
  - {shape: {box: [5.064, 0.422, 0.4]}, pose: [-0.422, 3.376]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [-0.633, 3.798]}
  - {shape: {box: [0.422, 0.844, 0.4]}, pose: [-2.743, 4.431]}
  - {shape: {box: [4.642, 0.422, 0.4]}, pose: [0.633, 4.642]}
  - {shape: {box: [5.908, 0.422, 0.4]}, pose: [0.000, 5.064]}
