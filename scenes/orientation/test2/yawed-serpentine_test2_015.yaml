# yawed-serpentine_test2_015: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.00, 239 yaw step(s) of 2.5 deg (grid 0.020 m, 1580086 nodes expanded)
# needs a turn: the goal yaw -0.828 rad is 2.412 rad from the start yaw 1.584 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000026: agent_radius=0.230 corridor=1.45 cell=0.667 shape=box object=0.407x0.407 corners=9 run=5 yaw=1.584 goal_yaw=-0.828 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   #########..#
#   #########..#
#   #########.##
#   ########..##
#   #.........##
#   #..#########
#   #.##########
#   #..#########
#   #.........##
#   ########..##
#   #########.##
#   ########..##
#   #.........##
#   #..#########
#   #.##########
#   #..#########
#   #.........##
#   ########..##
#   #########.##
#   ########..##
#   #.........##
#   #..#########
#   ############
name: yawed-serpentine_test2_015
bounds: [-4.002, -8.004, 4.002, 8.004]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-3.002, -7.004]
object:
  shape: {box: [0.407, 0.407, 0.200]}
  start: [-2.335, -6.337, 1.584]
goal: {center: [2.334, 7.003], size: [0.400, 0.400], yaw: -0.828, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.004, 0.667, 0.4]}, pose: [0.000, -7.671]}
  - {shape: {box: [0.667, 1.334, 0.4]}, pose: [-3.669, -6.670]}
  - {shape: {box: [6.003, 0.667, 0.4]}, pose: [1.000, -7.004]}
  - {shape: {box: [1.334, 3.335, 0.4]}, pose: [3.335, -5.003]}
  - {shape: {box: [5.336, 0.667, 0.4]}, pose: [-1.334, -5.670]}
  - {shape: {box: [6.003, 0.667, 0.4]}, pose: [-1.001, -5.003]}
  - {shape: {box: [5.336, 0.667, 0.4]}, pose: [-1.334, -4.336]}
  - {shape: {box: [0.667, 3.335, 0.4]}, pose: [-3.669, -2.335]}
  - {shape: {box: [6.003, 0.667, 0.4]}, pose: [1.000, -3.002]}
  - {shape: {box: [6.670, 0.667, 0.4]}, pose: [0.667, -2.335]}
  - {shape: {box: [6.003, 0.667, 0.4]}, pose: [1.000, -1.668]}
  - {shape: {box: [1.334, 3.335, 0.4]}, pose: [3.335, 0.333]}
  - {shape: {box: [5.336, 0.667, 0.4]}, pose: [-1.334, -0.334]}
  - {shape: {box: [6.003, 0.667, 0.4]}, pose: [-1.001, 0.333]}
  - {shape: {box: [5.336, 0.667, 0.4]}, pose: [-1.334, 1.000]}
  - {shape: {box: [0.667, 3.335, 0.4]}, pose: [-3.669, 3.002]}
  - {shape: {box: [6.003, 0.667, 0.4]}, pose: [1.000, 2.334]}
  - {shape: {box: [6.670, 0.667, 0.4]}, pose: [0.667, 3.002]}
  - {shape: {box: [6.003, 0.667, 0.4]}, pose: [1.000, 3.668]}
  - {shape: {box: [1.334, 2.001, 0.4]}, pose: [3.335, 5.002]}
  - {shape: {box: [5.336, 0.667, 0.4]}, pose: [-1.334, 5.002]}
  - {shape: {box: [6.003, 2.001, 0.4]}, pose: [-1.001, 6.336]}
  - {shape: {box: [0.667, 1.334, 0.4]}, pose: [3.668, 6.670]}
  - {shape: {box: [8.004, 0.667, 0.4]}, pose: [0.000, 7.670]}
