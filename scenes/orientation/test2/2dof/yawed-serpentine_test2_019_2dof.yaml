# yawed-serpentine_test2_019: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.380 rad is 0.391 rad from the start yaw -0.771 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000034: agent_radius=0.160 corridor=1.42 cell=0.454 shape=cylinder object=0.295x0.295 corners=4 run=12 yaw=-0.771 goal_yaw=-0.380 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##################
#   ###############..#
#   #................#
#   #..###############
#   #.################
#   #..###############
#   #................#
#   ###############..#
#   ################.#
#   ###############..#
#   #................#
#   #..###############
#   ##################
name: yawed-serpentine_test2_019_2dof
bounds: [-4.086, -2.951, 4.086, 2.951]
robot: robots/disc_agent_r160.urdf
agent_start: [-3.405, -1.816]
object:
  shape: {cylinder: [0.147, 0.200]}
  start: [-2.951, -1.816, -0.771]
goal: {center: [3.405, 1.816], size: [0.272, 0.272], yaw: -0.380, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.172, 0.454, 0.4]}, pose: [0.000, -2.724]}
  - {shape: {box: [0.454, 0.908, 0.4]}, pose: [-3.859, -2.043]}
  - {shape: {box: [6.810, 0.454, 0.4]}, pose: [0.681, -2.270]}
  - {shape: {box: [0.454, 2.270, 0.4]}, pose: [3.859, -0.908]}
  - {shape: {box: [6.810, 0.454, 0.4]}, pose: [-0.681, -1.362]}
  - {shape: {box: [7.264, 0.454, 0.4]}, pose: [-0.454, -0.908]}
  - {shape: {box: [6.810, 0.454, 0.4]}, pose: [-0.681, -0.454]}
  - {shape: {box: [0.454, 2.270, 0.4]}, pose: [-3.859, 0.908]}
  - {shape: {box: [6.810, 0.454, 0.4]}, pose: [0.681, 0.454]}
  - {shape: {box: [7.264, 0.454, 0.4]}, pose: [0.454, 0.908]}
  - {shape: {box: [6.810, 0.454, 0.4]}, pose: [0.681, 1.362]}
  - {shape: {box: [0.454, 0.908, 0.4]}, pose: [3.859, 2.043]}
  - {shape: {box: [6.810, 0.454, 0.4]}, pose: [-0.681, 2.270]}
  - {shape: {box: [8.172, 0.454, 0.4]}, pose: [0.000, 2.724]}
