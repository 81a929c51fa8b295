# yawed-serpentine_test3_023: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 135deg, 184 yaw step(s) of 2.5 deg (grid 0.020 m, 1278434 nodes expanded)
# needs a turn: the goal yaw 2.674 rad is 2.030 rad from the start yaw 0.644 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000028: agent_radius=0.200 corridor=1.43 cell=0.572 shape=cylinder object=0.366x0.366 corners=9 run=7 yaw=0.644 goal_yaw=2.674 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   ###########..#
#   ###########..#
#   ###########.##
#   ##########..##
#   #...........##
#   #..###########
#   #.############
#   #..###########
#   #...........##
#   ##########..##
#   ###########.##
#   ##########..##
#   #...........##
#   #..###########
#   #.############
#   #..###########
#   #...........##
#   ##########..##
#   ###########.##
#   ##########..##
#   #...........##
#   #..###########
#   ##############
name: yawed-serpentine_test3_023
bounds: [-4.004, -6.864, 4.004, 6.864]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-2.574, -6.006]
object:
  shape: {cylinder: [0.183, 0.200]}
  start: [-2.574, -5.434, 0.644]
goal: {center: [2.574, 6.006], size: [0.343, 0.343], yaw: 2.674, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.008, 0.572, 0.4]}, pose: [0.000, -6.578]}
  - {shape: {box: [0.572, 1.144, 0.4]}, pose: [-3.718, -5.720]}
  - {shape: {box: [6.292, 0.572, 0.4]}, pose: [0.858, -6.006]}
  - {shape: {box: [1.144, 2.860, 0.4]}, pose: [3.432, -4.290]}
  - {shape: {box: [5.720, 0.572, 0.4]}, pose: [-1.144, -4.862]}
  - {shape: {box: [6.292, 0.572, 0.4]}, pose: [-0.858, -4.290]}
  - {shape: {box: [5.720, 0.572, 0.4]}, pose: [-1.144, -3.718]}
  - {shape: {box: [0.572, 2.860, 0.4]}, pose: [-3.718, -2.002]}
  - {shape: {box: [6.292, 0.572, 0.4]}, pose: [0.858, -2.574]}
  - {shape: {box: [6.864, 0.572, 0.4]}, pose: [0.572, -2.002]}
  - {shape: {box: [6.292, 0.572, 0.4]}, pose: [0.858, -1.430]}
  - {shape: {box: [1.144, 2.860, 0.4]}, pose: [3.432, 0.286]}
  - {shape: {box: [5.720, 0.572, 0.4]}, pose: [-1.144, -0.286]}
  - {shape: {box: [6.292, 0.572, 0.4]}, pose: [-0.858, 0.286]}
  - {shape: {box: [5.720, 0.572, 0.4]}, pose: [-1.144, 0.858]}
  - {shape: {box: [0.572, 2.860, 0.4]}, pose: [-3.718, 2.574]}
  - {shape: {box: [6.292, 0.572, 0.4]}, pose: [0.858, 2.002]}
  - {shape: {box: [6.864, 0.572, 0.4]}, pose: [0.572, 2.574]}
  - {shape: {box: [6.292, 0.572, 0.4]}, pose: [0.858, 3.146]}
  - {shape: {box: [1.144, 1.716, 0.4]}, pose: [3.432, 4.290]}
  - {shape: {box: [5.720, 0.572, 0.4]}, pose: [-1.144, 4.290]}
  - {shape: {box: [6.292, 1.716, 0.4]}, pose: [-0.858, 5.434]}
  - {shape: {box: [0.572, 1.144, 0.4]}, pose: [3.718, 5.720]}
  - {shape: {box: [8.008, 0.572, 0.4]}, pose: [0.000, 6.578]}
