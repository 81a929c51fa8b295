# yawed-maze_test2_029: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.415 rad is 1.884 rad from the start yaw 0.469 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000061: agent_radius=0.220 corridor=1.45 cell=0.638 shape=ell object=0.434x0.434 size=14 yaw=0.469 goal_yaw=-1.415 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   ##############
#   #..#######..##
#   #...........##
#   ##########.###
#   #..#..#..#.###
#   #..#.....#.###
#   #.##.##.##.###
#   #..#..#..#..##
#   #.....#.....##
#   ##########.###
#   #..#######..##
#   #...........##
#   ##############
name: yawed-maze_test2_029_2dof
bounds: [-4.466, -4.466, 4.466, 4.466]
robot: robots/disc_agent_r220.urdf
agent_start: [2.233, 1.595]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.723333}}
  start: [-3.509, 2.233, 0.469]
goal: {center: [-3.509, -3.509], size: [0.383, 0.383], yaw: -1.415, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.932, 0.638, 0.4]}, pose: [0.000, -4.147]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [-4.147, -3.190]}
  - {shape: {box: [1.276, 1.276, 0.4]}, pose: [3.828, -3.190]}
  - {shape: {box: [4.466, 0.638, 0.4]}, pose: [-0.319, -2.871]}
  - {shape: {box: [6.380, 0.638, 0.4]}, pose: [-1.276, -2.233]}
  - {shape: {box: [1.914, 0.638, 0.4]}, pose: [3.509, -2.233]}
  - {shape: {box: [0.638, 3.190, 0.4]}, pose: [-4.147, -0.319]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [-0.319, -1.276]}
  - {shape: {box: [1.276, 1.276, 0.4]}, pose: [3.828, -1.276]}
  - {shape: {box: [0.638, 0.638, 0.4]}, pose: [-2.233, -0.957]}
  - {shape: {box: [0.638, 0.638, 0.4]}, pose: [1.595, -0.957]}
  - {shape: {box: [1.276, 0.638, 0.4]}, pose: [-2.552, -0.319]}
  - {shape: {box: [1.276, 0.638, 0.4]}, pose: [-0.638, -0.319]}
  - {shape: {box: [1.276, 0.638, 0.4]}, pose: [1.276, -0.319]}
  - {shape: {box: [1.914, 2.552, 0.4]}, pose: [3.509, 0.638]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [-2.233, 0.638]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [1.595, 0.638]}
  - {shape: {box: [0.638, 0.638, 0.4]}, pose: [-0.319, 0.957]}
  - {shape: {box: [6.380, 0.638, 0.4]}, pose: [-1.276, 1.595]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [-4.147, 2.552]}
  - {shape: {box: [1.276, 1.276, 0.4]}, pose: [3.828, 2.552]}
  - {shape: {box: [4.466, 0.638, 0.4]}, pose: [-0.319, 2.871]}
  - {shape: {box: [8.932, 1.276, 0.4]}, pose: [0.000, 3.828]}
