# yawed-maze_test3_025: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.027 rad is 1.928 rad from the start yaw 1.955 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000041: agent_radius=0.240 corridor=1.33 cell=0.638 shape=stick aspect=4 object=0.107x0.427 size=12 yaw=1.955 goal_yaw=0.027 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..####..###
#   #........###
#   #.#####.####
#   #.##..#.####
#   #.##..#.####
#   #.##.##.####
#   #..#..#..###
#   #.....#..###
#   ############
name: yawed-maze_test3_025_2dof
bounds: [-3.828, -3.828, 3.828, 3.828]
robot: robots/disc_agent_r240.urdf
agent_start: [-0.319, -2.233]
object:
  shape: {box: [0.107, 0.427, 0.200]}
  start: [0.957, -0.957, 1.955]
goal: {center: [-0.957, -2.871], size: [0.383, 0.383], yaw: 0.027, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.656, 0.638, 0.4]}, pose: [0.000, -3.509]}
  - {shape: {box: [0.638, 5.104, 0.4]}, pose: [-3.509, -0.638]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [0.319, -2.552]}
  - {shape: {box: [1.914, 1.276, 0.4]}, pose: [2.871, -2.552]}
  - {shape: {box: [0.638, 0.638, 0.4]}, pose: [-1.595, -2.233]}
  - {shape: {box: [1.276, 1.914, 0.4]}, pose: [-1.914, -0.957]}
  - {shape: {box: [1.276, 0.638, 0.4]}, pose: [0.000, -1.595]}
  - {shape: {box: [2.552, 2.552, 0.4]}, pose: [2.552, -0.638]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [0.319, -0.638]}
  - {shape: {box: [3.190, 0.638, 0.4]}, pose: [-0.957, 0.319]}
  - {shape: {box: [1.914, 1.276, 0.4]}, pose: [2.871, 1.276]}
  - {shape: {box: [2.552, 0.638, 0.4]}, pose: [-0.638, 1.595]}
  - {shape: {box: [7.656, 1.914, 0.4]}, pose: [0.000, 2.871]}
