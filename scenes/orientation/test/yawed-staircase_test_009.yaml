# yawed-staircase_test_009: orientation test problem of `regrasp scenes --family yawed-staircase --set test` (the staircase family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 69 yaw step(s) of 2.5 deg (grid 0.020 m, 35526 nodes expanded)
# needs a turn: the goal yaw -0.007 rad is 2.841 rad from the start yaw -2.848 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 1000012: agent_radius=0.110 corridor=1.19 cell=0.262 shape=box object=0.152x0.152 corners=1 run=1 yaw=-2.848 goal_yaw=-0.007 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########
#   #####..#
#   #####..#
#   #####.##
#   ####..##
#   #.....##
#   #..#####
#   ########
name: yawed-staircase_test_009
bounds: [-1.048, -1.048, 1.048, 1.048]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-0.393, -0.655]
object:
  shape: {box: [0.152, 0.152, 0.200]}
  start: [-0.393, -0.393, -2.848]
goal: {center: [0.393, 0.655], size: [0.157, 0.157], yaw: -0.007, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [2.096, 0.262, 0.4]}, pose: [0.000, -0.917]}
  - {shape: {box: [0.262, 0.524, 0.4]}, pose: [-0.917, -0.524]}
  - {shape: {box: [1.310, 0.262, 0.4]}, pose: [0.393, -0.655]}
  - {shape: {box: [0.524, 0.786, 0.4]}, pose: [0.786, -0.131]}
  - {shape: {box: [1.048, 0.262, 0.4]}, pose: [-0.524, -0.131]}
  - {shape: {box: [1.310, 0.786, 0.4]}, pose: [-0.393, 0.393]}
  - {shape: {box: [0.262, 0.524, 0.4]}, pose: [0.917, 0.524]}
  - {shape: {box: [2.096, 0.262, 0.4]}, pose: [0.000, 0.917]}
