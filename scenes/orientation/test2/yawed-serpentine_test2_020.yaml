# yawed-serpentine_test2_020: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 127 yaw step(s) of 2.5 deg (grid 0.020 m, 198820 nodes expanded)
# needs a turn: the goal yaw 3.115 rad is 1.440 rad from the start yaw -1.728 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000035: agent_radius=0.120 corridor=1.40 cell=0.336 shape=box object=0.198x0.198 corners=4 run=7 yaw=-1.728 goal_yaw=3.115 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #############
#   ##########..#
#   #...........#
#   #..##########
#   #.###########
#   #..##########
#   #...........#
#   ##########..#
#   ###########.#
#   ##########..#
#   #...........#
#   #..##########
#   #############
name: yawed-serpentine_test2_020
bounds: [-2.184, -2.184, 2.184, 2.184]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.680, -1.680]
object:
  shape: {box: [0.198, 0.198, 0.200]}
  start: [-1.344, -1.344, -1.728]
goal: {center: [1.680, 1.344], size: [0.202, 0.202], yaw: 3.115, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.368, 0.336, 0.4]}, pose: [0.000, -2.016]}
  - {shape: {box: [0.336, 0.672, 0.4]}, pose: [-2.016, -1.512]}
  - {shape: {box: [3.360, 0.336, 0.4]}, pose: [0.504, -1.680]}
  - {shape: {box: [0.336, 1.680, 0.4]}, pose: [2.016, -0.672]}
  - {shape: {box: [3.360, 0.336, 0.4]}, pose: [-0.504, -1.008]}
  - {shape: {box: [3.696, 0.336, 0.4]}, pose: [-0.336, -0.672]}
  - {shape: {box: [3.360, 0.336, 0.4]}, pose: [-0.504, -0.336]}
  - {shape: {box: [0.336, 1.680, 0.4]}, pose: [-2.016, 0.672]}
  - {shape: {box: [3.360, 0.336, 0.4]}, pose: [0.504, 0.336]}
  - {shape: {box: [3.696, 0.336, 0.4]}, pose: [0.336, 0.672]}
  - {shape: {box: [3.360, 0.336, 0.4]}, pose: [0.504, 1.008]}
  - {shape: {box: [0.336, 0.672, 0.4]}, pose: [2.016, 1.512]}
  - {shape: {box: [3.360, 0.336, 0.4]}, pose: [-0.504, 1.680]}
  - {shape: {box: [4.368, 0.336, 0.4]}, pose: [0.000, 2.016]}
