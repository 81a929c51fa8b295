# yawed-serpentine_test3_001: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part2 side-x +0.00, 215 yaw step(s) of 2.5 deg (grid 0.020 m, 2505433 nodes expanded)
# needs a turn: the goal yaw 2.187 rad is 2.065 rad from the start yaw 0.122 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000004: agent_radius=0.130 corridor=1.33 cell=0.346 shape=ell object=0.235x0.235 corners=11 run=4 yaw=0.122 goal_yaw=2.187 yaw_tolerance=0.200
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
#   ##.########
#   ##..#######
#   ##........#
#   ########..#
#   #########.#
#   ########..#
#   ##........#
#   ##..#######
#   ###########
name: yawed-serpentine_test3_001
bounds: [-1.903, -4.844, 1.903, 4.844]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-1.038, -3.979]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.391667}}
  start: [-0.692, -3.979, 0.122]
goal: {center: [-1.038, 4.325], size: [0.208, 0.208], yaw: 2.187, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.806, 0.346, 0.4]}, pose: [0.000, -4.671]}
  - {shape: {box: [0.692, 0.692, 0.4]}, pose: [-1.557, -4.152]}
  - {shape: {box: [2.422, 0.346, 0.4]}, pose: [0.692, -4.325]}
  - {shape: {box: [0.346, 1.730, 0.4]}, pose: [1.730, -3.287]}
  - {shape: {box: [2.768, 0.346, 0.4]}, pose: [-0.519, -3.633]}
  - {shape: {box: [3.114, 0.346, 0.4]}, pose: [-0.346, -3.287]}
  - {shape: {box: [2.768, 0.346, 0.4]}, pose: [-0.519, -2.941]}
  - {shape: {box: [0.692, 1.730, 0.4]}, pose: [-1.557, -1.903]}
  - {shape: {box: [2.422, 0.346, 0.4]}, pose: [0.692, -2.249]}
  - {shape: {box: [2.768, 0.346, 0.4]}, pose: [0.519, -1.903]}
  - {shape: {box: [2.422, 0.346, 0.4]}, pose: [0.692, -1.557]}
  - {shape: {box: [0.346, 1.730, 0.4]}, pose: [1.730, -0.519]}
  - {shape: {box: [2.768, 0.346, 0.4]}, pose: [-0.519, -0.865]}
  - {shape: {box: [3.114, 0.346, 0.4]}, pose: [-0.346, -0.519]}
  - {shape: {box: [2.768, 0.346, 0.4]}, pose: [-0.519, -0.173]}
  - {shape: {box: [0.692, 1.730, 0.4]}, pose: [-1.557, 0.865]}
  - {shape: {box: [2.422, 0.346, 0.4]}, pose: [0.692, 0.519]}
  - {shape: {box: [2.768, 0.346, 0.4]}, pose: [0.519, 0.865]}
  - {shape: {box: [2.422, 0.346, 0.4]}, pose: [0.692, 1.211]}
  - {shape: {box: [0.346, 1.730, 0.4]}, pose: [1.730, 2.249]}
  - {shape: {box: [2.768, 0.346, 0.4]}, pose: [-0.519, 1.903]}
  - {shape: {box: [3.114, 0.346, 0.4]}, pose: [-0.346, 2.249]}
  - {shape: {box: [2.768, 0.346, 0.4]}, pose: [-0.519, 2.595]}
  - {shape: {box: [0.692, 1.038, 0.4]}, pose: [-1.557, 3.287]}
  - {shape: {box: [2.422, 0.346, 0.4]}, pose: [0.692, 3.287]}
  - {shape: {box: [2.768, 1.038, 0.4]}, pose: [0.519, 3.979]}
  - {shape: {box: [0.346, 0.692, 0.4]}, pose: [-1.730, 4.152]}
  - {shape: {box: [3.806, 0.346, 0.4]}, pose: [0.000, 4.671]}
