# yawed-serpentine_test2_017: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.25, 164 yaw step(s) of 2.5 deg (grid 0.020 m, 1728892 nodes expanded)
# needs a turn: the goal yaw -1.642 rad is 1.244 rad from the start yaw -2.886 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000029: agent_radius=0.200 corridor=1.49 cell=0.596 shape=box object=0.387x0.387 corners=6 run=9 yaw=-2.886 goal_yaw=-1.642 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   #..############
#   #.............#
#   ############..#
#   #############.#
#   ############..#
#   #.............#
#   #..############
#   #.#############
#   #..############
#   #.............#
#   ############..#
#   #############.#
#   ############..#
#   #.............#
#   #..############
#   ###############
name: yawed-serpentine_test2_017
bounds: [-4.470, -5.066, 4.470, 5.066]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-3.576, -4.172]
object:
  shape: {box: [0.387, 0.387, 0.200]}
  start: [-2.980, -3.576, -2.886]
goal: {center: [-3.576, 3.576], size: [0.358, 0.358], yaw: -1.642, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.940, 0.596, 0.4]}, pose: [0.000, -4.768]}
  - {shape: {box: [0.596, 1.192, 0.4]}, pose: [-4.172, -3.874]}
  - {shape: {box: [7.152, 0.596, 0.4]}, pose: [0.894, -4.172]}
  - {shape: {box: [0.596, 2.980, 0.4]}, pose: [4.172, -2.384]}
  - {shape: {box: [7.152, 0.596, 0.4]}, pose: [-0.894, -2.980]}
  - {shape: {box: [7.748, 0.596, 0.4]}, pose: [-0.596, -2.384]}
  - {shape: {box: [7.152, 0.596, 0.4]}, pose: [-0.894, -1.788]}
  - {shape: {box: [0.596, 2.980, 0.4]}, pose: [-4.172, 0.000]}
  - {shape: {box: [7.152, 0.596, 0.4]}, pose: [0.894, -0.596]}
  - {shape: {box: [7.748, 0.596, 0.4]}, pose: [0.596, 0.000]}
  - {shape: {box: [7.152, 0.596, 0.4]}, pose: [0.894, 0.596]}
  - {shape: {box: [0.596, 2.980, 0.4]}, pose: [4.172, 2.384]}
  - {shape: {box: [7.152, 0.596, 0.4]}, pose: [-0.894, 1.788]}
  - {shape: {box: [7.748, 0.596, 0.4]}, pose: [-0.596, 2.384]}
  - {shape: {box: [7.152, 0.596, 0.4]}, pose: [-0.894, 2.980]}
  - {shape: {box: [0.596, 1.192, 0.4]}, pose: [-4.172, 3.874]}
  - {shape: {box: [7.152, 0.596, 0.4]}, pose: [0.894, 4.172]}
  - {shape: {box: [8.940, 0.596, 0.4]}, pose: [0.000, 4.768]}
