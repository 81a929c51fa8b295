# yawed-serpentine_test2_006: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.237 rad is 1.630 rad from the start yaw -2.416 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000009: agent_radius=0.180 corridor=1.26 cell=0.454 shape=cylinder object=0.318x0.318 corners=4 run=11 yaw=-2.416 goal_yaw=2.237 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #################
#   ##############..#
#   #...............#
#   #..##############
#   #.###############
#   #..##############
#   #...............#
#   ##############..#
#   ###############.#
#   ##############..#
#   #...............#
#   #..##############
#   #################
name: yawed-serpentine_test2_006_2dof
bounds: [-3.859, -2.951, 3.859, 2.951]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.724, -2.270]
object:
  shape: {cylinder: [0.159, 0.200]}
  start: [-2.724, -1.816, -2.416]
goal: {center: [3.178, 1.816], size: [0.272, 0.272], yaw: 2.237, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.718, 0.454, 0.4]}, pose: [0.000, -2.724]}
  - {shape: {box: [0.454, 0.908, 0.4]}, pose: [-3.632, -2.043]}
  - {shape: {box: [6.356, 0.454, 0.4]}, pose: [0.681, -2.270]}
  - {shape: {box: [0.454, 2.270, 0.4]}, pose: [3.632, -0.908]}
  - {shape: {box: [6.356, 0.454, 0.4]}, pose: [-0.681, -1.362]}
  - {shape: {box: [6.810, 0.454, 0.4]}, pose: [-0.454, -0.908]}
  - {shape: {box: [6.356, 0.454, 0.4]}, pose: [-0.681, -0.454]}
  - {shape: {box: [0.454, 2.270, 0.4]}, pose: [-3.632, 0.908]}
  - {shape: {box: [6.356, 0.454, 0.4]}, pose: [0.681, 0.454]}
  - {shape: {box: [6.810, 0.454, 0.4]}, pose: [0.454, 0.908]}
  - {shape: {box: [6.356, 0.454, 0.4]}, pose: [0.681, 1.362]}
  - {shape: {box: [0.454, 0.908, 0.4]}, pose: [3.632, 2.043]}
  - {shape: {box: [6.356, 0.454, 0.4]}, pose: [-0.681, 2.270]}
  - {shape: {box: [7.718, 0.454, 0.4]}, pose: [0.000, 2.724]}
