# yawed-staircase_dev_007: orientation dev problem of `regrasp scenes --family yawed-staircase --set dev` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.282 rad is 1.067 rad from the start yaw -2.349 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 7: agent_radius=0.210 corridor=1.48 cell=0.622 shape=stick aspect=3 object=0.089x0.267 corners=4 run=3 yaw=-2.349 goal_yaw=-1.282 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #####################
#   ##################..#
#   #############.......#
#   #############..######
#   #############.#######
#   #############.#######
#   #############.#######
#   ############..#######
#   #######.......#######
#   #######..############
#   #######.#############
#   #######.#############
#   #######.#############
#   ######..#############
#   #.......#############
#   #..##################
#   #####################
name: yawed-staircase_dev_007_2dof
bounds: [-6.531, -5.287, 6.531, 5.287]
robot: robots/disc_agent_r210.urdf
agent_start: [-5.598, -4.354]
object:
  shape: {box: [0.089, 0.267, 0.200]}
  start: [-4.976, -3.732, -2.349]
goal: {center: [5.598, 3.732], size: [0.373, 0.373], yaw: -1.282, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [13.062, 0.622, 0.4]}, pose: [0.000, -4.976]}
  - {shape: {box: [0.622, 1.244, 0.4]}, pose: [-6.220, -4.043]}
  - {shape: {box: [11.196, 0.622, 0.4]}, pose: [0.933, -4.354]}
  - {shape: {box: [8.086, 3.110, 0.4]}, pose: [2.488, -2.488]}
  - {shape: {box: [3.732, 0.622, 0.4]}, pose: [-4.665, -3.110]}
  - {shape: {box: [4.354, 3.110, 0.4]}, pose: [-4.354, -1.244]}
  - {shape: {box: [7.464, 0.622, 0.4]}, pose: [2.799, -0.622]}
  - {shape: {box: [4.354, 3.110, 0.4]}, pose: [4.354, 1.244]}
  - {shape: {box: [7.464, 0.622, 0.4]}, pose: [-2.799, 0.622]}
  - {shape: {box: [8.086, 3.110, 0.4]}, pose: [-2.488, 2.488]}
  - {shape: {box: [3.732, 0.622, 0.4]}, pose: [4.665, 3.110]}
  - {shape: {box: [0.622, 1.244, 0.4]}, pose: [6.220, 4.043]}
  - {shape: {box: [11.196, 0.622, 0.4]}, pose: [-0.933, 4.354]}
  - {shape: {box: [13.062, 0.622, 0.4]}, pose: [0.000, 4.976]}
