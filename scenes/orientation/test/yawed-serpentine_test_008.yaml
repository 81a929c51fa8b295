# yawed-serpentine_test_008: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x -0.25, 77 yaw step(s) of 2.5 deg (grid 0.020 m, 1307146 nodes expanded)
# needs a turn: the goal yaw -2.804 rad is 2.917 rad from the start yaw 0.113 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000009: agent_radius=0.120 corridor=1.40 cell=0.336 shape=stick aspect=2 object=0.088x0.175 corners=3 run=8 yaw=0.113 goal_yaw=-2.804 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   #..############
#   #..############
#   ##.############
#   ##..###########
#   ##............#
#   ############..#
#   #############.#
#   ############..#
#   ##............#
#   ##..###########
#   ###############
name: yawed-serpentine_test_008
bounds: [-2.520, -2.016, 2.520, 2.016]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.680, -1.176]
object:
  shape: {box: [0.088, 0.175, 0.200]}
  start: [-1.344, -1.176, 0.113]
goal: {center: [-1.680, 1.512], size: [0.202, 0.202], yaw: -2.804, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.040, 0.336, 0.4]}, pose: [0.000, -1.848]}
  - {shape: {box: [0.672, 0.672, 0.4]}, pose: [-2.184, -1.344]}
  - {shape: {box: [3.696, 0.336, 0.4]}, pose: [0.672, -1.512]}
  - {shape: {box: [0.336, 1.680, 0.4]}, pose: [2.352, -0.504]}
  - {shape: {box: [4.032, 0.336, 0.4]}, pose: [-0.504, -0.840]}
  - {shape: {box: [4.368, 0.336, 0.4]}, pose: [-0.336, -0.504]}
  - {shape: {box: [4.032, 0.336, 0.4]}, pose: [-0.504, -0.168]}
  - {shape: {box: [0.672, 1.008, 0.4]}, pose: [-2.184, 0.504]}
  - {shape: {box: [3.696, 0.336, 0.4]}, pose: [0.672, 0.504]}
  - {shape: {box: [4.032, 1.008, 0.4]}, pose: [0.504, 1.176]}
  - {shape: {box: [0.336, 0.672, 0.4]}, pose: [-2.352, 1.344]}
  - {shape: {box: [5.040, 0.336, 0.4]}, pose: [0.000, 1.848]}
