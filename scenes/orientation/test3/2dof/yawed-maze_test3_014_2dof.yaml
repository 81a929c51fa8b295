# yawed-maze_test3_014: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.806 rad is 2.289 rad from the start yaw -3.095 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000026: agent_radius=0.220 corridor=1.17 cell=0.515 shape=ell object=0.232x0.232 size=8 yaw=-3.095 goal_yaw=-0.806 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #.....##
#   ####.###
#   #..#..##
#   #.....##
#   ########
name: yawed-maze_test3_014_2dof
bounds: [-2.060, -2.060, 2.060, 2.060]
robot: robots/disc_agent_r220.urdf
agent_start: [-0.772, -0.772]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.386667}}
  start: [-1.288, 0.257, -3.095]
goal: {center: [-1.288, -1.288], size: [0.309, 0.309], yaw: -0.806, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.120, 0.515, 0.4]}, pose: [0.000, -1.802]}
  - {shape: {box: [0.515, 1.030, 0.4]}, pose: [-1.802, -1.030]}
  - {shape: {box: [1.030, 1.030, 0.4]}, pose: [1.545, -1.030]}
  - {shape: {box: [0.515, 0.515, 0.4]}, pose: [-0.258, -0.772]}
  - {shape: {box: [2.060, 0.515, 0.4]}, pose: [-1.030, -0.258]}
  - {shape: {box: [1.545, 0.515, 0.4]}, pose: [1.288, -0.258]}
  - {shape: {box: [0.515, 1.030, 0.4]}, pose: [-1.802, 0.515]}
  - {shape: {box: [1.030, 1.030, 0.4]}, pose: [1.545, 0.515]}
  - {shape: {box: [0.515, 0.515, 0.4]}, pose: [-0.258, 0.772]}
  - {shape: {box: [4.120, 1.030, 0.4]}, pose: [0.000, 1.545]}
