# yawed-maze_test_005: orientation test problem of `regrasp scenes --family yawed-maze --set test` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 65 yaw step(s) of 2.5 deg (grid 0.020 m, 329359 nodes expanded)
# needs a turn: the goal yaw -0.989 rad is 3.018 rad from the start yaw 2.029 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 1000009: agent_radius=0.200 corridor=1.49 cell=0.596 shape=stick aspect=2 object=0.399x0.200 size=8 yaw=2.029 goal_yaw=-0.989 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #.....##
#   #.######
#   #..#..##
#   #.....##
#   ########
name: yawed-maze_test_005
bounds: [-2.384, -2.384, 2.384, 2.384]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.298, -0.894]
object:
  shape: {box: [0.399, 0.200, 0.200]}
  start: [0.298, -1.490, 2.029]
goal: {center: [-1.490, 0.298], size: [0.358, 0.358], yaw: -0.989, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.768, 0.596, 0.4]}, pose: [0.000, -2.086]}
  - {shape: {box: [0.596, 2.980, 0.4]}, pose: [-2.086, -0.298]}
  - {shape: {box: [1.192, 1.192, 0.4]}, pose: [1.788, -1.192]}
  - {shape: {box: [0.596, 0.596, 0.4]}, pose: [-0.298, -0.894]}
  - {shape: {box: [3.576, 0.596, 0.4]}, pose: [0.596, -0.298]}
  - {shape: {box: [1.192, 1.192, 0.4]}, pose: [1.788, 0.596]}
  - {shape: {box: [0.596, 0.596, 0.4]}, pose: [-0.298, 0.894]}
  - {shape: {box: [4.768, 1.192, 0.4]}, pose: [0.000, 1.788]}
