# yawed-staircase_test3_011: orientation test3 problem of `regrasp scenes --family yawed-staircase --set test3` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 180deg, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 136491 nodes expanded)
# needs a turn: no
# yawed-staircase seed 3000015: agent_radius=0.120 corridor=1.38 cell=0.331 shape=cylinder object=0.149x0.149 corners=2 run=1 yaw=-0.139 goal_yaw=-0.045 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###########
#   ########..#
#   #####.....#
#   #####..####
#   #####.#####
#   ####..#####
#   #.....#####
#   #..########
#   ###########
name: yawed-staircase_test3_011
bounds: [-1.821, -1.490, 1.821, 1.490]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.324, -0.993]
object:
  shape: {cylinder: [0.074, 0.200]}
  start: [-0.993, -0.662, -0.139]
goal: {center: [1.324, 0.662], size: [0.199, 0.199], yaw: -0.045, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [0.000, -1.324]}
  - {shape: {box: [0.331, 0.662, 0.4]}, pose: [-1.655, -0.828]}
  - {shape: {box: [2.648, 0.331, 0.4]}, pose: [0.497, -0.993]}
  - {shape: {box: [1.655, 0.993, 0.4]}, pose: [0.993, -0.331]}
  - {shape: {box: [1.324, 0.331, 0.4]}, pose: [-1.159, -0.331]}
  - {shape: {box: [1.655, 0.993, 0.4]}, pose: [-0.993, 0.331]}
  - {shape: {box: [1.324, 0.331, 0.4]}, pose: [1.159, 0.331]}
  - {shape: {box: [0.331, 0.662, 0.4]}, pose: [1.655, 0.828]}
  - {shape: {box: [2.648, 0.331, 0.4]}, pose: [-0.496, 0.993]}
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [0.000, 1.324]}
