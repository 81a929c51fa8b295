# yawed-serpentine_test2_021: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 135deg, 144 yaw step(s) of 2.5 deg (grid 0.020 m, 583207 nodes expanded)
# needs a turn: the goal yaw 2.099 rad is 1.129 rad from the start yaw 0.970 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000036: agent_radius=0.100 corridor=1.47 cell=0.294 shape=cylinder object=0.144x0.144 corners=13 run=5 yaw=0.970 goal_yaw=2.099 yaw_tolerance=0.200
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
#   #.##########
#   #..#########
#   #.........##
#   ########..##
#   #########.##
#   ########..##
#   #.........##
#   #..#########
#   ############
name: yawed-serpentine_test2_021
bounds: [-1.764, -4.704, 1.764, 4.704]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-1.323, -3.969]
object:
  shape: {cylinder: [0.072, 0.200]}
  start: [-1.029, -3.969, 0.970]
goal: {center: [1.029, 4.263], size: [0.176, 0.176], yaw: 2.099, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.528, 0.294, 0.4]}, pose: [0.000, -4.557]}
  - {shape: {box: [0.294, 0.588, 0.4]}, pose: [-1.617, -4.116]}
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [0.441, -4.263]}
  - {shape: {box: [0.588, 1.470, 0.4]}, pose: [1.470, -3.381]}
  - {shape: {box: [2.352, 0.294, 0.4]}, pose: [-0.588, -3.675]}
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [-0.441, -3.381]}
  - {shape: {box: [2.352, 0.294, 0.4]}, pose: [-0.588, -3.087]}
  - {shape: {box: [0.294, 1.470, 0.4]}, pose: [-1.617, -2.205]}
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [0.441, -2.499]}
  - {shape: {box: [2.940, 0.294, 0.4]}, pose: [0.294, -2.205]}
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [0.441, -1.911]}
  - {shape: {box: [0.588, 1.470, 0.4]}, pose: [1.470, -1.029]}
  - {shape: {box: [2.352, 0.294, 0.4]}, pose: [-0.588, -1.323]}
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [-0.441, -1.029]}
  - {shape: {box: [2.352, 0.294, 0.4]}, pose: [-0.588, -0.735]}
  - {shape: {box: [0.294, 1.470, 0.4]}, pose: [-1.617, 0.147]}
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [0.441, -0.147]}
  - {shape: {box: [2.940, 0.294, 0.4]}, pose: [0.294, 0.147]}
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [0.441, 0.441]}
  - {shape: {box: [0.588, 1.470, 0.4]}, pose: [1.470, 1.323]}
  - {shape: {box: [2.352, 0.294, 0.4]}, pose: [-0.588, 1.029]}
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [-0.441, 1.323]}
  - {shape: {box: [2.352, 0.294, 0.4]}, pose: [-0.588, 1.617]}
  - {shape: {box: [0.294, 1.470, 0.4]}, pose: [-1.617, 2.499]}
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [0.441, 2.205]}
  - {shape: {box: [2.940, 0.294, 0.4]}, pose: [0.294, 2.499]}
  - {shape: {box: [2.646, 0.294, 0.4]}, pose: [0.441, 2.793]}
  - {shape: {box: [0.588, 0.882, 0.4]}, pose: [1.470, 3.381]}
  - {shape: {box: [2.352, 0.294, 0.4]}, pose: [-0.588, 3.381]}
  - {shape: {box: [2.646, 0.882, 0.4]}, pose: [-0.441, 3.969]}
  - {shape: {box: [0.294, 0.588, 0.4]}, pose: [1.617, 4.116]}
  - {shape: {box: [3.528, 0.294, 0.4]}, pose: [0.000, 4.557]}
