# yawed-serpentine_test3_008: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 0deg, 58 yaw step(s) of 2.5 deg (grid 0.020 m, 630196 nodes expanded)
# needs a turn: the goal yaw 0.044 rad is 2.111 rad from the start yaw -2.067 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000013: agent_radius=0.210 corridor=1.40 cell=0.588 shape=cylinder object=0.247x0.247 corners=2 run=6 yaw=-2.067 goal_yaw=0.044 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   ############
name: yawed-serpentine_test3_008
bounds: [-3.528, -2.646, 3.528, 2.646]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-2.646, -1.764]
object:
  shape: {cylinder: [0.123, 0.200]}
  start: [-2.058, -1.176, -2.067]
goal: {center: [-2.646, 1.176], size: [0.353, 0.353], yaw: 0.044, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.056, 0.588, 0.4]}, pose: [0.000, -2.352]}
  - {shape: {box: [0.588, 1.176, 0.4]}, pose: [-3.234, -1.470]}
  - {shape: {box: [5.292, 0.588, 0.4]}, pose: [0.882, -1.764]}
  - {shape: {box: [0.588, 2.940, 0.4]}, pose: [3.234, 0.000]}
  - {shape: {box: [5.292, 0.588, 0.4]}, pose: [-0.882, -0.588]}
  - {shape: {box: [5.880, 0.588, 0.4]}, pose: [-0.588, 0.000]}
  - {shape: {box: [5.292, 0.588, 0.4]}, pose: [-0.882, 0.588]}
  - {shape: {box: [0.588, 1.176, 0.4]}, pose: [-3.234, 1.470]}
  - {shape: {box: [5.292, 0.588, 0.4]}, pose: [0.882, 1.764]}
  - {shape: {box: [7.056, 0.588, 0.4]}, pose: [0.000, 2.352]}
