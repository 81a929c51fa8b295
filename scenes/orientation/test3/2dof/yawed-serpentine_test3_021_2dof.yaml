# yawed-serpentine_test3_021: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.916 rad is 2.647 rad from the start yaw -0.269 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000026: agent_radius=0.240 corridor=1.17 cell=0.562 shape=box object=0.303x0.303 corners=4 run=10 yaw=-0.269 goal_yaw=-2.916 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ################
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
name: yawed-serpentine_test3_021_2dof
bounds: [-4.496, -3.653, 4.496, 3.653]
robot: robots/disc_agent_r240.urdf
agent_start: [-3.653, -2.810]
object:
  shape: {box: [0.303, 0.303, 0.200]}
  start: [-3.091, -2.248, -0.269]
goal: {center: [3.653, 2.248], size: [0.337, 0.337], yaw: -2.916, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.992, 0.562, 0.4]}, pose: [0.000, -3.372]}
  - {shape: {box: [0.562, 1.124, 0.4]}, pose: [-4.215, -2.529]}
  - {shape: {box: [7.306, 0.562, 0.4]}, pose: [0.843, -2.810]}
  - {shape: {box: [0.562, 2.810, 0.4]}, pose: [4.215, -1.124]}
  - {shape: {box: [7.306, 0.562, 0.4]}, pose: [-0.843, -1.686]}
  - {shape: {box: [7.868, 0.562, 0.4]}, pose: [-0.562, -1.124]}
  - {shape: {box: [7.306, 0.562, 0.4]}, pose: [-0.843, -0.562]}
  - {shape: {box: [0.562, 2.810, 0.4]}, pose: [-4.215, 1.124]}
  - {shape: {box: [7.306, 0.562, 0.4]}, pose: [0.843, 0.562]}
  - {shape: {box: [7.868, 0.562, 0.4]}, pose: [0.562, 1.124]}
  - {shape: {box: [7.306, 0.562, 0.4]}, pose: [0.843, 1.686]}
  - {shape: {box: [0.562, 1.124, 0.4]}, pose: [4.215, 2.529]}
  - {shape: {box: [7.306, 0.562, 0.4]}, pose: [-0.843, 2.810]}
  - {shape: {box: [8.992, 0.562, 0.4]}, pose: [0.000, 3.372]}
