# yawed-maze_test_007: orientation test problem of `regrasp scenes --family yawed-maze --set test` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.615 rad is 1.387 rad from the start yaw -0.228 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 1000012: agent_radius=0.130 corridor=1.48 cell=0.385 shape=stick aspect=5 object=0.189x0.038 size=9 yaw=-0.228 goal_yaw=-1.615 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #########
#   #########
#   #########
#   #..#..###
#   #.....###
#   #.#######
#   #..#..###
#   #.....###
#   #########
name: yawed-maze_test_007_2dof
bounds: [-1.732, -1.732, 1.732, 1.732]
robot: robots/disc_agent_r130.urdf
agent_start: [0.000, -0.770]
object:
  shape: {box: [0.189, 0.038, 0.200]}
  start: [0.000, 0.000, -0.228]
goal: {center: [0.000, -1.155], size: [0.231, 0.231], yaw: -1.615, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.465, 0.385, 0.4]}, pose: [0.000, -1.540]}
  - {shape: {box: [0.385, 1.925, 0.4]}, pose: [-1.540, -0.385]}
  - {shape: {box: [1.155, 0.770, 0.4]}, pose: [1.155, -0.962]}
  - {shape: {box: [0.385, 0.385, 0.4]}, pose: [-0.385, -0.770]}
  - {shape: {box: [2.695, 0.385, 0.4]}, pose: [0.385, -0.385]}
  - {shape: {box: [1.155, 0.770, 0.4]}, pose: [1.155, 0.193]}
  - {shape: {box: [0.385, 0.385, 0.4]}, pose: [-0.385, 0.385]}
  - {shape: {box: [3.465, 1.155, 0.4]}, pose: [0.000, 1.155]}
