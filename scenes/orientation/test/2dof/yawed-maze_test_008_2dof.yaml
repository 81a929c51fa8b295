# yawed-maze_test_008: orientation test problem of `regrasp scenes --family yawed-maze --set test` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.376 rad is 1.425 rad from the start yaw 2.482 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 1000016: agent_radius=0.130 corridor=1.31 cell=0.341 shape=cylinder object=0.208x0.208 size=8 yaw=2.482 goal_yaw=-2.376 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #.....##
#   #.######
#   #..#..##
#   #.....##
#   ########
name: yawed-maze_test_008_2dof
bounds: [-1.364, -1.364, 1.364, 1.364]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.512, -0.853]
object:
  shape: {cylinder: [0.104, 0.200]}
  start: [-0.853, -0.853, 2.482]
goal: {center: [0.171, 0.171], size: [0.205, 0.205], yaw: -2.376, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [2.728, 0.341, 0.4]}, pose: [0.000, -1.194]}
  - {shape: {box: [0.341, 1.705, 0.4]}, pose: [-1.194, -0.171]}
  - {shape: {box: [0.682, 0.682, 0.4]}, pose: [1.023, -0.682]}
  - {shape: {box: [0.341, 0.341, 0.4]}, pose: [-0.171, -0.512]}
  - {shape: {box: [2.046, 0.341, 0.4]}, pose: [0.341, -0.171]}
  - {shape: {box: [0.682, 0.682, 0.4]}, pose: [1.023, 0.341]}
  - {shape: {box: [0.341, 0.341, 0.4]}, pose: [-0.171, 0.512]}
  - {shape: {box: [2.728, 0.682, 0.4]}, pose: [0.000, 1.023]}
