# yawed-serpentine_test2_005: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 51 yaw step(s) of 2.5 deg (grid 0.020 m, 3108620 nodes expanded)
# needs a turn: the goal yaw 2.021 rad is 1.869 rad from the start yaw -2.393 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000006: agent_radius=0.200 corridor=1.37 cell=0.548 shape=stick aspect=5 object=0.061x0.307 corners=14 run=6 yaw=-2.393 goal_yaw=2.021 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   #.##########
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   #.##########
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   #.##########
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   ############
name: yawed-serpentine_test2_005
bounds: [-3.288, -9.042, 3.288, 9.042]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-1.918, -8.220]
object:
  shape: {box: [0.061, 0.307, 0.200]}
  start: [-1.918, -7.672, -2.393]
goal: {center: [-2.466, 7.672], size: [0.329, 0.329], yaw: 2.021, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.576, 0.548, 0.4]}, pose: [0.000, -8.768]}
  - {shape: {box: [0.548, 1.096, 0.4]}, pose: [-3.014, -7.946]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [0.822, -8.220]}
  - {shape: {box: [0.548, 2.740, 0.4]}, pose: [3.014, -6.576]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [-0.822, -7.124]}
  - {shape: {box: [5.480, 0.548, 0.4]}, pose: [-0.548, -6.576]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [-0.822, -6.028]}
  - {shape: {box: [0.548, 2.740, 0.4]}, pose: [-3.014, -4.384]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [0.822, -4.932]}
  - {shape: {box: [5.480, 0.548, 0.4]}, pose: [0.548, -4.384]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [0.822, -3.836]}
  - {shape: {box: [0.548, 2.740, 0.4]}, pose: [3.014, -2.192]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [-0.822, -2.740]}
  - {shape: {box: [5.480, 0.548, 0.4]}, pose: [-0.548, -2.192]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [-0.822, -1.644]}
  - {shape: {box: [0.548, 2.740, 0.4]}, pose: [-3.014, 0.000]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [0.822, -0.548]}
  - {shape: {box: [5.480, 0.548, 0.4]}, pose: [0.548, 0.000]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [0.822, 0.548]}
  - {shape: {box: [0.548, 2.740, 0.4]}, pose: [3.014, 2.192]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [-0.822, 1.644]}
  - {shape: {box: [5.480, 0.548, 0.4]}, pose: [-0.548, 2.192]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [-0.822, 2.740]}
  - {shape: {box: [0.548, 2.740, 0.4]}, pose: [-3.014, 4.384]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [0.822, 3.836]}
  - {shape: {box: [5.480, 0.548, 0.4]}, pose: [0.548, 4.384]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [0.822, 4.932]}
  - {shape: {box: [0.548, 2.740, 0.4]}, pose: [3.014, 6.576]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [-0.822, 6.028]}
  - {shape: {box: [5.480, 0.548, 0.4]}, pose: [-0.548, 6.576]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [-0.822, 7.124]}
  - {shape: {box: [0.548, 1.096, 0.4]}, pose: [-3.014, 7.946]}
  - {shape: {box: [4.932, 0.548, 0.4]}, pose: [0.822, 8.220]}
  - {shape: {box: [6.576, 0.548, 0.4]}, pose: [0.000, 8.768]}
