# yawed-staircase_test2_030: orientation test2 problem of `regrasp scenes --family yawed-staircase --set test2` (the staircase family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.230 rad is 2.403 rad from the start yaw -2.650 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-staircase seed 2000041: agent_radius=0.240 corridor=1.36 cell=0.653 shape=stick aspect=3 object=0.359x0.120 corners=4 run=1 yaw=-2.650 goal_yaw=1.230 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   ############..#
#   #########.....#
#   #########..####
#   #########.#####
#   ########..#####
#   #####.....#####
#   #####..########
#   #####.#########
#   ####..#########
#   #.....#########
#   #..############
#   ###############
name: yawed-staircase_test2_030_2dof
bounds: [-4.897, -4.245, 4.897, 4.245]
robot: robots/disc_agent_r240.urdf
agent_start: [-3.265, -3.265]
object:
  shape: {box: [0.359, 0.120, 0.200]}
  start: [-3.265, -2.612, -2.650]
goal: {center: [3.918, 2.612], size: [0.392, 0.392], yaw: 1.230, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [9.795, 0.653, 0.4]}, pose: [0.000, -3.918]}
  - {shape: {box: [0.653, 1.306, 0.4]}, pose: [-4.571, -2.939]}
  - {shape: {box: [7.836, 0.653, 0.4]}, pose: [0.980, -3.265]}
  - {shape: {box: [5.877, 1.959, 0.4]}, pose: [1.959, -1.959]}
  - {shape: {box: [2.612, 0.653, 0.4]}, pose: [-3.591, -1.959]}
  - {shape: {box: [3.265, 1.959, 0.4]}, pose: [-3.265, -0.653]}
  - {shape: {box: [5.224, 0.653, 0.4]}, pose: [2.285, -0.653]}
  - {shape: {box: [3.265, 1.959, 0.4]}, pose: [3.265, 0.653]}
  - {shape: {box: [5.224, 0.653, 0.4]}, pose: [-2.285, 0.653]}
  - {shape: {box: [5.877, 1.959, 0.4]}, pose: [-1.959, 1.959]}
  - {shape: {box: [2.612, 0.653, 0.4]}, pose: [3.592, 1.959]}
  - {shape: {box: [0.653, 1.306, 0.4]}, pose: [4.571, 2.938]}
  - {shape: {box: [7.836, 0.653, 0.4]}, pose: [-0.979, 3.265]}
  - {shape: {box: [9.795, 0.653, 0.4]}, pose: [0.000, 3.918]}
