# yawed-maze_test2_009: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.396 rad is 1.233 rad from the start yaw -0.837 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000020: agent_radius=0.120 corridor=1.18 cell=0.283 shape=cylinder object=0.184x0.184 size=8 yaw=-0.837 goal_yaw=0.396 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #.....##
#   ####.###
#   #..#..##
#   #.....##
#   ########
name: yawed-maze_test2_009_2dof
bounds: [-1.132, -1.132, 1.132, 1.132]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.707, -0.424]
object:
  shape: {cylinder: [0.092, 0.200]}
  start: [-0.707, 0.141, -0.837]
goal: {center: [-0.707, -0.707], size: [0.170, 0.170], yaw: 0.396, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [2.264, 0.283, 0.4]}, pose: [0.000, -0.990]}
  - {shape: {box: [0.283, 0.566, 0.4]}, pose: [-0.990, -0.566]}
  - {shape: {box: [0.566, 0.566, 0.4]}, pose: [0.849, -0.566]}
  - {shape: {box: [0.283, 0.283, 0.4]}, pose: [-0.141, -0.424]}
  - {shape: {box: [1.132, 0.283, 0.4]}, pose: [-0.566, -0.141]}
  - {shape: {box: [0.849, 0.283, 0.4]}, pose: [0.708, -0.141]}
  - {shape: {box: [0.283, 0.566, 0.4]}, pose: [-0.990, 0.283]}
  - {shape: {box: [0.566, 0.566, 0.4]}, pose: [0.849, 0.283]}
  - {shape: {box: [0.283, 0.283, 0.4]}, pose: [-0.141, 0.424]}
  - {shape: {box: [2.264, 0.566, 0.4]}, pose: [0.000, 0.849]}
