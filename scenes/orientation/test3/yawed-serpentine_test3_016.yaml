# yawed-serpentine_test3_016: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 45deg, 73 yaw step(s) of 2.5 deg (grid 0.020 m, 491486 nodes expanded)
# needs a turn: no
# yawed-serpentine seed 3000021: agent_radius=0.240 corridor=1.15 cell=0.552 shape=cylinder object=0.254x0.254 corners=4 run=3 yaw=2.937 goal_yaw=2.979 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #########
#   ######..#
#   #.......#
#   #..######
#   #.#######
#   #..######
#   #.......#
#   ######..#
#   #######.#
#   ######..#
#   #.......#
#   #..######
#   #########
name: yawed-serpentine_test3_016
bounds: [-2.484, -3.588, 2.484, 3.588]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-1.656, -2.208]
object:
  shape: {cylinder: [0.127, 0.200]}
  start: [-1.104, -2.208, 2.937]
goal: {center: [1.656, 2.208], size: [0.331, 0.331], yaw: 2.979, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.968, 0.552, 0.4]}, pose: [0.000, -3.312]}
  - {shape: {box: [0.552, 1.104, 0.4]}, pose: [-2.208, -2.484]}
  - {shape: {box: [3.312, 0.552, 0.4]}, pose: [0.828, -2.760]}
  - {shape: {box: [0.552, 2.760, 0.4]}, pose: [2.208, -1.104]}
  - {shape: {box: [3.312, 0.552, 0.4]}, pose: [-0.828, -1.656]}
  - {shape: {box: [3.864, 0.552, 0.4]}, pose: [-0.552, -1.104]}
  - {shape: {box: [3.312, 0.552, 0.4]}, pose: [-0.828, -0.552]}
  - {shape: {box: [0.552, 2.760, 0.4]}, pose: [-2.208, 1.104]}
  - {shape: {box: [3.312, 0.552, 0.4]}, pose: [0.828, 0.552]}
  - {shape: {box: [3.864, 0.552, 0.4]}, pose: [0.552, 1.104]}
  - {shape: {box: [3.312, 0.552, 0.4]}, pose: [0.828, 1.656]}
  - {shape: {box: [0.552, 1.104, 0.4]}, pose: [2.208, 2.484]}
  - {shape: {box: [3.312, 0.552, 0.4]}, pose: [-0.828, 2.760]}
  - {shape: {box: [4.968, 0.552, 0.4]}, pose: [0.000, 3.312]}
