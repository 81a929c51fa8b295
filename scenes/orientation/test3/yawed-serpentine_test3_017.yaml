# yawed-serpentine_test3_017: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 2 yaw step(s) of 2.5 deg (grid 0.020 m, 3109854 nodes expanded)
# needs a turn: the goal yaw -1.745 rad is 0.261 rad from the start yaw -1.484 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000022: agent_radius=0.200 corridor=1.42 cell=0.568 shape=stick aspect=5 object=0.048x0.239 corners=5 run=8 yaw=-1.484 goal_yaw=-1.745 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   ############..#
#   ############..#
#   ############.##
#   ###########..##
#   #............##
#   #..############
#   #.#############
#   #..############
#   #............##
#   ###########..##
#   ############.##
#   ###########..##
#   #............##
#   #..############
#   ###############
name: yawed-serpentine_test3_017
bounds: [-4.260, -4.544, 4.260, 4.544]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-3.408, -3.692]
object:
  shape: {box: [0.048, 0.239, 0.200]}
  start: [-2.840, -3.124, -1.484]
goal: {center: [2.840, 3.692], size: [0.341, 0.341], yaw: -1.745, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.520, 0.568, 0.4]}, pose: [0.000, -4.260]}
  - {shape: {box: [0.568, 1.136, 0.4]}, pose: [-3.976, -3.408]}
  - {shape: {box: [6.816, 0.568, 0.4]}, pose: [0.852, -3.692]}
  - {shape: {box: [1.136, 2.840, 0.4]}, pose: [3.692, -1.988]}
  - {shape: {box: [6.248, 0.568, 0.4]}, pose: [-1.136, -2.556]}
  - {shape: {box: [6.816, 0.568, 0.4]}, pose: [-0.852, -1.988]}
  - {shape: {box: [6.248, 0.568, 0.4]}, pose: [-1.136, -1.420]}
  - {shape: {box: [0.568, 2.840, 0.4]}, pose: [-3.976, 0.284]}
  - {shape: {box: [6.816, 0.568, 0.4]}, pose: [0.852, -0.284]}
  - {shape: {box: [7.384, 0.568, 0.4]}, pose: [0.568, 0.284]}
  - {shape: {box: [6.816, 0.568, 0.4]}, pose: [0.852, 0.852]}
  - {shape: {box: [1.136, 1.704, 0.4]}, pose: [3.692, 1.988]}
  - {shape: {box: [6.248, 0.568, 0.4]}, pose: [-1.136, 1.988]}
  - {shape: {box: [6.816, 1.704, 0.4]}, pose: [-0.852, 3.124]}
  - {shape: {box: [0.568, 1.136, 0.4]}, pose: [3.976, 3.408]}
  - {shape: {box: [8.520, 0.568, 0.4]}, pose: [0.000, 4.260]}
