# yawed-serpentine_test2_024: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 72 yaw step(s) of 2.5 deg (grid 0.020 m, 443977 nodes expanded)
# needs a turn: no
# yawed-serpentine seed 2000041: agent_radius=0.150 corridor=1.34 cell=0.402 shape=stick aspect=2 object=0.209x0.105 corners=5 run=3 yaw=-0.477 goal_yaw=-0.476 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #######..#
#   #######..#
#   #######.##
#   ######..##
#   #.......##
#   #..#######
#   #.########
#   #..#######
#   #.......##
#   ######..##
#   #######.##
#   ######..##
#   #.......##
#   #..#######
#   ##########
name: yawed-serpentine_test2_024
bounds: [-2.010, -3.216, 2.010, 3.216]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-1.005, -2.613]
object:
  shape: {box: [0.209, 0.105, 0.200]}
  start: [-1.005, -2.211, -0.477]
goal: {center: [1.005, 2.613], size: [0.241, 0.241], yaw: -0.476, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.020, 0.402, 0.4]}, pose: [0.000, -3.015]}
  - {shape: {box: [0.402, 0.804, 0.4]}, pose: [-1.809, -2.412]}
  - {shape: {box: [2.814, 0.402, 0.4]}, pose: [0.603, -2.613]}
  - {shape: {box: [0.804, 2.010, 0.4]}, pose: [1.608, -1.407]}
  - {shape: {box: [2.412, 0.402, 0.4]}, pose: [-0.804, -1.809]}
  - {shape: {box: [2.814, 0.402, 0.4]}, pose: [-0.603, -1.407]}
  - {shape: {box: [2.412, 0.402, 0.4]}, pose: [-0.804, -1.005]}
  - {shape: {box: [0.402, 2.010, 0.4]}, pose: [-1.809, 0.201]}
  - {shape: {box: [2.814, 0.402, 0.4]}, pose: [0.603, -0.201]}
  - {shape: {box: [3.216, 0.402, 0.4]}, pose: [0.402, 0.201]}
  - {shape: {box: [2.814, 0.402, 0.4]}, pose: [0.603, 0.603]}
  - {shape: {box: [0.804, 1.206, 0.4]}, pose: [1.608, 1.407]}
  - {shape: {box: [2.412, 0.402, 0.4]}, pose: [-0.804, 1.407]}
  - {shape: {box: [2.814, 1.206, 0.4]}, pose: [-0.603, 2.211]}
  - {shape: {box: [0.402, 0.804, 0.4]}, pose: [1.809, 2.412]}
  - {shape: {box: [4.020, 0.402, 0.4]}, pose: [0.000, 3.015]}
