# yawed-serpentine_test2_009: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.00, 65 yaw step(s) of 2.5 deg (grid 0.020 m, 511598 nodes expanded)
# needs a turn: the goal yaw 1.174 rad is 0.548 rad from the start yaw 1.722 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000015: agent_radius=0.120 corridor=1.38 cell=0.331 shape=stick aspect=4 object=0.225x0.056 corners=8 run=8 yaw=1.722 goal_yaw=1.174 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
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
name: yawed-serpentine_test2_009
bounds: [-2.317, -3.476, 2.317, 3.476]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.490, -2.979]
object:
  shape: {box: [0.225, 0.056, 0.200]}
  start: [-1.490, -2.648, 1.722]
goal: {center: [1.821, 2.648], size: [0.199, 0.199], yaw: 1.174, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.634, 0.331, 0.4]}, pose: [0.000, -3.310]}
  - {shape: {box: [0.331, 0.662, 0.4]}, pose: [-2.151, -2.814]}
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [0.497, -2.979]}
  - {shape: {box: [0.331, 1.655, 0.4]}, pose: [2.152, -1.986]}
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [-0.497, -2.317]}
  - {shape: {box: [3.972, 0.331, 0.4]}, pose: [-0.331, -1.986]}
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [-0.497, -1.655]}
  - {shape: {box: [0.331, 1.655, 0.4]}, pose: [-2.151, -0.662]}
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [0.497, -0.993]}
  - {shape: {box: [3.972, 0.331, 0.4]}, pose: [0.331, -0.662]}
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [0.497, -0.331]}
  - {shape: {box: [0.331, 1.655, 0.4]}, pose: [2.152, 0.662]}
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [-0.497, 0.331]}
  - {shape: {box: [3.972, 0.331, 0.4]}, pose: [-0.331, 0.662]}
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [-0.497, 0.993]}
  - {shape: {box: [0.331, 1.655, 0.4]}, pose: [-2.151, 1.986]}
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [0.497, 1.655]}
  - {shape: {box: [3.972, 0.331, 0.4]}, pose: [0.331, 1.986]}
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [0.497, 2.317]}
  - {shape: {box: [0.331, 0.662, 0.4]}, pose: [2.152, 2.814]}
  - {shape: {box: [3.641, 0.331, 0.4]}, pose: [-0.497, 2.979]}
  - {shape: {box: [4.634, 0.331, 0.4]}, pose: [0.000, 3.310]}
