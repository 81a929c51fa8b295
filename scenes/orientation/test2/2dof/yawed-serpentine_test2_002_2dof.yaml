# yawed-serpentine_test2_002: orientation test2 problem of `regrasp scenes --family yawed-serpentine --set test2` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.424 rad is 2.580 rad from the start yaw -0.156 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 2000003: agent_radius=0.230 corridor=1.17 cell=0.538 shape=cylinder object=0.334x0.334 corners=2 run=8 yaw=-0.156 goal_yaw=2.424 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   #..###########
#   #............#
#   ###########..#
#   ############.#
#   ###########..#
#   #............#
#   #..###########
#   ##############
name: yawed-serpentine_test2_002_2dof
bounds: [-3.766, -2.421, 3.766, 2.421]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.959, -1.614]
object:
  shape: {cylinder: [0.167, 0.200]}
  start: [-2.421, -1.076, -0.156]
goal: {center: [-2.959, 1.076], size: [0.323, 0.323], yaw: 2.424, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.532, 0.538, 0.4]}, pose: [0.000, -2.152]}
  - {shape: {box: [0.538, 1.076, 0.4]}, pose: [-3.497, -1.345]}
  - {shape: {box: [5.918, 0.538, 0.4]}, pose: [0.807, -1.614]}
  - {shape: {box: [0.538, 2.690, 0.4]}, pose: [3.497, 0.000]}
  - {shape: {box: [5.918, 0.538, 0.4]}, pose: [-0.807, -0.538]}
  - {shape: {box: [6.456, 0.538, 0.4]}, pose: [-0.538, 0.000]}
  - {shape: {box: [5.918, 0.538, 0.4]}, pose: [-0.807, 0.538]}
  - {shape: {box: [0.538, 1.076, 0.4]}, pose: [-3.497, 1.345]}
  - {shape: {box: [5.918, 0.538, 0.4]}, pose: [0.807, 1.614]}
  - {shape: {box: [7.532, 0.538, 0.4]}, pose: [0.000, 2.152]}
