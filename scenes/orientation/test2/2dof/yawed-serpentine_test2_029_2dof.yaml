# yawed-serpentine_test2_029: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.632 rad is 1.576 rad from the start yaw 0.056 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000048: agent_radius=0.140 corridor=1.40 cell=0.392 shape=cylinder object=0.204x0.204 corners=9 run=11 yaw=0.056 goal_yaw=1.632 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##################
#   ###############..#
#   ###############..#
#   ###############.##
#   ##############..##
#   #...............##
#   #..###############
#   #.################
#   #..###############
#   #...............##
#   ##############..##
#   ###############.##
#   ##############..##
#   #...............##
#   #..###############
#   #.################
#   #..###############
#   #...............##
#   ##############..##
#   ###############.##
#   ##############..##
#   #...............##
#   #..###############
#   ##################
name: yawed-serpentine_test2_029_2dof
bounds: [-3.528, -4.704, 3.528, 4.704]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.548, -4.116]
object:
  shape: {cylinder: [0.102, 0.200]}
  start: [-2.548, -3.724, 0.056]
goal: {center: [2.548, 4.116], size: [0.235, 0.235], yaw: 1.632, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.056, 0.392, 0.4]}, pose: [0.000, -4.508]}
  - {shape: {box: [0.392, 0.784, 0.4]}, pose: [-3.332, -3.920]}
  - {shape: {box: [5.880, 0.392, 0.4]}, pose: [0.588, -4.116]}
  - {shape: {box: [0.784, 1.960, 0.4]}, pose: [3.136, -2.940]}
  - {shape: {box: [5.488, 0.392, 0.4]}, pose: [-0.784, -3.332]}
  - {shape: {box: [5.880, 0.392, 0.4]}, pose: [-0.588, -2.940]}
  - {shape: {box: [5.488, 0.392, 0.4]}, pose: [-0.784, -2.548]}
  - {shape: {box: [0.392, 1.960, 0.4]}, pose: [-3.332, -1.372]}
  - {shape: {box: [5.880, 0.392, 0.4]}, pose: [0.588, -1.764]}
  - {shape: {box: [6.272, 0.392, 0.4]}, pose: [0.392, -1.372]}
  - {shape: {box: [5.880, 0.392, 0.4]}, pose: [0.588, -0.980]}
  - {shape: {box: [0.784, 1.960, 0.4]}, pose: [3.136, 0.196]}
  - {shape: {box: [5.488, 0.392, 0.4]}, pose: [-0.784, -0.196]}
  - {shape: {box: [5.880, 0.392, 0.4]}, pose: [-0.588, 0.196]}
  - {shape: {box: [5.488, 0.392, 0.4]}, pose: [-0.784, 0.588]}
  - {shape: {box: [0.392, 1.960, 0.4]}, pose: [-3.332, 1.764]}
  - {shape: {box: [5.880, 0.392, 0.4]}, pose: [0.588, 1.372]}
  - {shape: {box: [6.272, 0.392, 0.4]}, pose: [0.392, 1.764]}
  - {shape: {box: [5.880, 0.392, 0.4]}, pose: [0.588, 2.156]}
  - {shape: {box: [0.784, 1.176, 0.4]}, pose: [3.136, 2.940]}
  - {shape: {box: [5.488, 0.392, 0.4]}, pose: [-0.784, 2.940]}
  - {shape: {box: [5.880, 1.176, 0.4]}, pose: [-0.588, 3.724]}
  - {shape: {box: [0.392, 0.784, 0.4]}, pose: [3.332, 3.920]}
  - {shape: {box: [7.056, 0.392, 0.4]}, pose: [0.000, 4.508]}
