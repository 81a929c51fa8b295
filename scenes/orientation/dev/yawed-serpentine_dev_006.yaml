# yawed-serpentine_dev_006: orientation dev problem of `regrasp scenes --family yawed-serpentine --set dev` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 110 yaw step(s) of 2.5 deg (grid 0.020 m, 244890 nodes expanded)
# needs a turn: the goal yaw -2.674 rad is 2.253 rad from the start yaw -0.421 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 10: agent_radius=0.250 corridor=1.19 cell=0.595 shape=box object=0.411x0.411 corners=2 run=9 yaw=-0.421 goal_yaw=-2.674 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   #..############
#   #.............#
#   ############..#
#   #############.#
#   ############..#
#   #.............#
#   #..############
#   ###############
name: yawed-serpentine_dev_006
bounds: [-4.462, -2.677, 4.462, 2.677]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-3.570, -1.785]
object:
  shape: {box: [0.411, 0.411, 0.200]}
  start: [-2.975, -1.190, -0.421]
goal: {center: [-3.570, 1.190], size: [0.357, 0.357], yaw: -2.674, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.925, 0.595, 0.4]}, pose: [0.000, -2.380]}
  - {shape: {box: [0.595, 1.190, 0.4]}, pose: [-4.165, -1.487]}
  - {shape: {box: [7.140, 0.595, 0.4]}, pose: [0.893, -1.785]}
  - {shape: {box: [0.595, 2.975, 0.4]}, pose: [4.165, 0.000]}
  - {shape: {box: [7.140, 0.595, 0.4]}, pose: [-0.892, -0.595]}
  - {shape: {box: [7.735, 0.595, 0.4]}, pose: [-0.595, 0.000]}
  - {shape: {box: [7.140, 0.595, 0.4]}, pose: [-0.892, 0.595]}
  - {shape: {box: [0.595, 1.190, 0.4]}, pose: [-4.165, 1.488]}
  - {shape: {box: [7.140, 0.595, 0.4]}, pose: [0.893, 1.785]}
  - {shape: {box: [8.925, 0.595, 0.4]}, pose: [0.000, 2.380]}
