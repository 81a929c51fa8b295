# yawed-serpentine_dev_002: orientation dev problem of `regrasp scenes --family yawed-serpentine --set dev` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.00, 69 yaw step(s) of 2.5 deg (grid 0.020 m, 2626509 nodes expanded)
# needs a turn: the goal yaw 2.106 rad is 0.934 rad from the start yaw 1.172 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 4: agent_radius=0.220 corridor=1.45 cell=0.638 shape=ell object=0.300x0.300 corners=10 run=10 yaw=1.172 goal_yaw=2.106 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ################
#   #..#############
#   #..............#
#   #############..#
#   ##############.#
#   #############..#
#   #..............#
#   #..#############
#   #.##############
#   #..#############
#   #..............#
#   #############..#
#   ##############.#
#   #############..#
#   #..............#
#   #..#############
#   #.##############
#   #..#############
#   #..............#
#   #############..#
#   ##############.#
#   #############..#
#   #..............#
#   #..#############
#   ################
name: yawed-serpentine_dev_002
bounds: [-5.104, -7.975, 5.104, 7.975]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [-3.509, -7.018]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.5}}
  start: [-3.509, -6.380, 1.172]
goal: {center: [-4.147, 6.380], size: [0.383, 0.383], yaw: 2.106, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [10.208, 0.638, 0.4]}, pose: [0.000, -7.656]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [-4.785, -6.699]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [0.957, -7.018]}
  - {shape: {box: [0.638, 3.190, 0.4]}, pose: [4.785, -5.104]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [-0.957, -5.742]}
  - {shape: {box: [8.932, 0.638, 0.4]}, pose: [-0.638, -5.104]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [-0.957, -4.466]}
  - {shape: {box: [0.638, 3.190, 0.4]}, pose: [-4.785, -2.552]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [0.957, -3.190]}
  - {shape: {box: [8.932, 0.638, 0.4]}, pose: [0.638, -2.552]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [0.957, -1.914]}
  - {shape: {box: [0.638, 3.190, 0.4]}, pose: [4.785, 0.000]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [-0.957, -0.638]}
  - {shape: {box: [8.932, 0.638, 0.4]}, pose: [-0.638, 0.000]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [-0.957, 0.638]}
  - {shape: {box: [0.638, 3.190, 0.4]}, pose: [-4.785, 2.552]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [0.957, 1.914]}
  - {shape: {box: [8.932, 0.638, 0.4]}, pose: [0.638, 2.552]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [0.957, 3.190]}
  - {shape: {box: [0.638, 3.190, 0.4]}, pose: [4.785, 5.104]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [-0.957, 4.466]}
  - {shape: {box: [8.932, 0.638, 0.4]}, pose: [-0.638, 5.104]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [-0.957, 5.742]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [-4.785, 6.699]}
  - {shape: {box: [8.294, 0.638, 0.4]}, pose: [0.957, 7.018]}
  - {shape: {box: [10.208, 0.638, 0.4]}, pose: [0.000, 7.656]}
