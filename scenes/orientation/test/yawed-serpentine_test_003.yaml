# yawed-serpentine_test_003: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+y +0.00, 22 yaw step(s) of 2.5 deg (grid 0.020 m, 975386 nodes expanded)
# needs a turn: the goal yaw -2.602 rad is 1.148 rad from the start yaw 2.533 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000004: agent_radius=0.200 corridor=1.23 cell=0.492 shape=stick aspect=5 object=0.251x0.050 corners=7 run=4 yaw=2.533 goal_yaw=-2.602 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###########
#   #..########
#   #..########
#   ##.########
#   ##..#######
#   ##........#
#   ########..#
#   #########.#
#   ########..#
#   ##........#
#   ##..#######
#   ##.########
#   ##..#######
#   ##........#
#   ########..#
#   #########.#
#   ########..#
#   ##........#
#   ##..#######
#   ###########
name: yawed-serpentine_test_003
bounds: [-2.706, -4.920, 2.706, 4.920]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-1.476, -4.182]
object:
  shape: {box: [0.251, 0.050, 0.200]}
  start: [-0.984, -3.690, 2.533]
goal: {center: [-1.476, 4.182], size: [0.295, 0.295], yaw: -2.602, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [0.000, -4.674]}
  - {shape: {box: [0.984, 0.984, 0.4]}, pose: [-2.214, -3.936]}
  - {shape: {box: [3.444, 0.492, 0.4]}, pose: [0.984, -4.182]}
  - {shape: {box: [0.492, 2.460, 0.4]}, pose: [2.460, -2.706]}
  - {shape: {box: [3.936, 0.492, 0.4]}, pose: [-0.738, -3.198]}
  - {shape: {box: [4.428, 0.492, 0.4]}, pose: [-0.492, -2.706]}
  - {shape: {box: [3.936, 0.492, 0.4]}, pose: [-0.738, -2.214]}
  - {shape: {box: [0.984, 2.460, 0.4]}, pose: [-2.214, -0.738]}
  - {shape: {box: [3.444, 0.492, 0.4]}, pose: [0.984, -1.230]}
  - {shape: {box: [3.936, 0.492, 0.4]}, pose: [0.738, -0.738]}
  - {shape: {box: [3.444, 0.492, 0.4]}, pose: [0.984, -0.246]}
  - {shape: {box: [0.492, 2.460, 0.4]}, pose: [2.460, 1.230]}
  - {shape: {box: [3.936, 0.492, 0.4]}, pose: [-0.738, 0.738]}
  - {shape: {box: [4.428, 0.492, 0.4]}, pose: [-0.492, 1.230]}
  - {shape: {box: [3.936, 0.492, 0.4]}, pose: [-0.738, 1.722]}
  - {shape: {box: [0.984, 1.476, 0.4]}, pose: [-2.214, 2.706]}
  - {shape: {box: [3.444, 0.492, 0.4]}, pose: [0.984, 2.706]}
  - {shape: {box: [3.936, 1.476, 0.4]}, pose: [0.738, 3.690]}
  - {shape: {box: [0.492, 0.984, 0.4]}, pose: [-2.460, 3.936]}
  - {shape: {box: [5.412, 0.492, 0.4]}, pose: [0.000, 4.674]}
