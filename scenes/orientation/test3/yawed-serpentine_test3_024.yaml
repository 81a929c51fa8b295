# yawed-serpentine_test3_024: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 90deg, 86 yaw step(s) of 2.5 deg (grid 0.020 m, 610026 nodes expanded)
# needs a turn: the goal yaw -1.729 rad is 1.663 rad from the start yaw 2.891 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000031: agent_radius=0.230 corridor=1.23 cell=0.566 shape=cylinder object=0.379x0.379 corners=2 run=10 yaw=2.891 goal_yaw=-1.729 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ################
#   #..#############
#   #..............#
#   #############..#
#   ##############.#
#   #############..#
#   #..............#
#   #..#############
#   ################
name: yawed-serpentine_test3_024
bounds: [-4.528, -2.547, 4.528, 2.547]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-3.113, -1.698]
object:
  shape: {cylinder: [0.190, 0.200]}
  start: [-3.113, -1.132, 2.891]
goal: {center: [-3.679, 1.132], size: [0.340, 0.340], yaw: -1.729, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [9.056, 0.566, 0.4]}, pose: [0.000, -2.264]}
  - {shape: {box: [0.566, 1.132, 0.4]}, pose: [-4.245, -1.415]}
  - {shape: {box: [7.358, 0.566, 0.4]}, pose: [0.849, -1.698]}
  - {shape: {box: [0.566, 2.830, 0.4]}, pose: [4.245, 0.000]}
  - {shape: {box: [7.358, 0.566, 0.4]}, pose: [-0.849, -0.566]}
  - {shape: {box: [7.924, 0.566, 0.4]}, pose: [-0.566, 0.000]}
  - {shape: {box: [7.358, 0.566, 0.4]}, pose: [-0.849, 0.566]}
  - {shape: {box: [0.566, 1.132, 0.4]}, pose: [-4.245, 1.415]}
  - {shape: {box: [7.358, 0.566, 0.4]}, pose: [0.849, 1.698]}
  - {shape: {box: [9.056, 0.566, 0.4]}, pose: [0.000, 2.264]}
