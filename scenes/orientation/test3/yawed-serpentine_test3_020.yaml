# yawed-serpentine_test3_020: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 482 yaw step(s) of 2.5 deg (grid 0.020 m, 796799 nodes expanded)
# needs a turn: the goal yaw -2.206 rad is 2.253 rad from the start yaw 0.047 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000025: agent_radius=0.210 corridor=1.17 cell=0.491 shape=box object=0.309x0.309 corners=15 run=5 yaw=0.047 goal_yaw=-2.206 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   #..#########
#   #..#########
#   ##.#########
#   ##..########
#   ##.........#
#   #########..#
#   ##########.#
#   #########..#
#   ##.........#
#   ##..########
#   ##.#########
#   ##..########
#   ##.........#
#   #########..#
#   ##########.#
#   #########..#
#   ##.........#
#   ##..########
#   ##.#########
#   ##..########
#   ##.........#
#   #########..#
#   ##########.#
#   #########..#
#   ##.........#
#   ##..########
#   ##.#########
#   ##..########
#   ##.........#
#   #########..#
#   ##########.#
#   #########..#
#   ##.........#
#   ##..########
#   ############
name: yawed-serpentine_test3_020
bounds: [-2.946, -8.838, 2.946, 8.838]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-1.718, -8.101]
object:
  shape: {box: [0.309, 0.309, 0.200]}
  start: [-1.227, -7.610, 0.047]
goal: {center: [-1.718, 8.101], size: [0.295, 0.295], yaw: -2.206, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.892, 0.491, 0.4]}, pose: [0.000, -8.592]}
  - {shape: {box: [0.982, 0.982, 0.4]}, pose: [-2.455, -7.856]}
  - {shape: {box: [3.928, 0.491, 0.4]}, pose: [0.982, -8.101]}
  - {shape: {box: [0.491, 2.455, 0.4]}, pose: [2.700, -6.628]}
  - {shape: {box: [4.419, 0.491, 0.4]}, pose: [-0.736, -7.119]}
  - {shape: {box: [4.910, 0.491, 0.4]}, pose: [-0.491, -6.628]}
  - {shape: {box: [4.419, 0.491, 0.4]}, pose: [-0.736, -6.137]}
  - {shape: {box: [0.982, 2.455, 0.4]}, pose: [-2.455, -4.664]}
  - {shape: {box: [3.928, 0.491, 0.4]}, pose: [0.982, -5.155]}
  - {shape: {box: [4.419, 0.491, 0.4]}, pose: [0.737, -4.664]}
  - {shape: {box: [3.928, 0.491, 0.4]}, pose: [0.982, -4.173]}
  - {shape: {box: [0.491, 2.455, 0.4]}, pose: [2.700, -2.700]}
  - {shape: {box: [4.419, 0.491, 0.4]}, pose: [-0.736, -3.191]}
  - {shape: {box: [4.910, 0.491, 0.4]}, pose: [-0.491, -2.700]}
  - {shape: {box: [4.419, 0.491, 0.4]}, pose: [-0.736, -2.209]}
  - {shape: {box: [0.982, 2.455, 0.4]}, pose: [-2.455, -0.736]}
  - {shape: {box: [3.928, 0.491, 0.4]}, pose: [0.982, -1.227]}
  - {shape: {box: [4.419, 0.491, 0.4]}, pose: [0.737, -0.736]}
  - {shape: {box: [3.928, 0.491, 0.4]}, pose: [0.982, -0.245]}
  - {shape: {box: [0.491, 2.455, 0.4]}, pose: [2.700, 1.228]}
  - {shape: {box: [4.419, 0.491, 0.4]}, pose: [-0.736, 0.737]}
  - {shape: {box: [4.910, 0.491, 0.4]}, pose: [-0.491, 1.228]}
  - {shape: {box: [4.419, 0.491, 0.4]}, pose: [-0.736, 1.719]}
  - {shape: {box: [0.982, 2.455, 0.4]}, pose: [-2.455, 3.192]}
  - {shape: {box: [3.928, 0.491, 0.4]}, pose: [0.982, 2.700]}
  - {shape: {box: [4.419, 0.491, 0.4]}, pose: [0.737, 3.192]}
  - {shape: {box: [3.928, 0.491, 0.4]}, pose: [0.982, 3.683]}
  - {shape: {box: [0.491, 2.455, 0.4]}, pose: [2.700, 5.155]}
  - {shape: {box: [4.419, 0.491, 0.4]}, pose: [-0.736, 4.665]}
  - {shape: {box: [4.910, 0.491, 0.4]}, pose: [-0.491, 5.155]}
  - {shape: {box: [4.419, 0.491, 0.4]}, pose: [-0.736, 5.647]}
  - {shape: {box: [0.982, 1.473, 0.4]}, pose: [-2.455, 6.629]}
  - {shape: {box: [3.928, 0.491, 0.4]}, pose: [0.982, 6.629]}
  - {shape: {box: [4.419, 1.473, 0.4]}, pose: [0.737, 7.611]}
  - {shape: {box: [0.491, 0.982, 0.4]}, pose: [-2.700, 7.856]}
  - {shape: {box: [5.892, 0.491, 0.4]}, pose: [0.000, 8.592]}
