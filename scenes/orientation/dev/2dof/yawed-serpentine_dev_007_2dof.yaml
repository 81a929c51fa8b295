# yawed-serpentine_dev_007: orientation dev problem of `regrasp scenes --family yawed-serpentine --set dev` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.495 rad is 3.089 rad from the start yaw -1.594 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 11: agent_radius=0.240 corridor=1.30 cell=0.624 shape=stick aspect=5 object=0.061x0.306 corners=5 run=8 yaw=-1.594 goal_yaw=1.495 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   ############..#
#   ############..#
#   ############.##
#   ###########..##
#   #............##
#   #..############
#   #.#############
#   #..############
#   #............##
#   ###########..##
#   ############.##
#   ###########..##
#   #............##
#   #..############
#   ###############
name: yawed-serpentine_dev_007_2dof
bounds: [-4.680, -4.992, 4.680, 4.992]
robot: robots/disc_agent_r240.urdf
agent_start: [-3.744, -4.056]
object:
  shape: {box: [0.061, 0.306, 0.200]}
  start: [-3.120, -3.432, -1.594]
goal: {center: [3.120, 4.056], size: [0.374, 0.374], yaw: 1.495, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [9.360, 0.624, 0.4]}, pose: [0.000, -4.680]}
  - {shape: {box: [0.624, 1.248, 0.4]}, pose: [-4.368, -3.744]}
  - {shape: {box: [7.488, 0.624, 0.4]}, pose: [0.936, -4.056]}
  - {shape: {box: [1.248, 3.120, 0.4]}, pose: [4.056, -2.184]}
  - {shape: {box: [6.864, 0.624, 0.4]}, pose: [-1.248, -2.808]}
  - {shape: {box: [7.488, 0.624, 0.4]}, pose: [-0.936, -2.184]}
  - {shape: {box: [6.864, 0.624, 0.4]}, pose: [-1.248, -1.560]}
  - {shape: {box: [0.624, 3.120, 0.4]}, pose: [-4.368, 0.312]}
  - {shape: {box: [7.488, 0.624, 0.4]}, pose: [0.936, -0.312]}
  - {shape: {box: [8.112, 0.624, 0.4]}, pose: [0.624, 0.312]}
  - {shape: {box: [7.488, 0.624, 0.4]}, pose: [0.936, 0.936]}
  - {shape: {box: [1.248, 1.872, 0.4]}, pose: [4.056, 2.184]}
  - {shape: {box: [6.864, 0.624, 0.4]}, pose: [-1.248, 2.184]}
  - {shape: {box: [7.488, 1.872, 0.4]}, pose: [-0.936, 3.432]}
  - {shape: {box: [0.624, 1.248, 0.4]}, pose: [4.368, 3.744]}
  - {shape: {box: [9.360, 0.624, 0.4]}, pose: [0.000, 4.680]}
