# yawed-maze_dev_010: orientation dev problem of `regrasp scenes --family yawed-maze --set dev` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.285 rad is 1.081 rad from the start yaw 0.796 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 15: agent_radius=0.150 corridor=1.44 cell=0.432 shape=stick aspect=2 object=0.138x0.276 size=8 yaw=0.796 goal_yaw=-0.285 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #.....##
#   #.##.###
#   #..#..##
#   #..#..##
#   ########
name: yawed-maze_dev_010_2dof
bounds: [-1.728, -1.728, 1.728, 1.728]
robot: robots/disc_agent_r150.urdf
agent_start: [-0.216, 0.216]
object:
  shape: {box: [0.138, 0.276, 0.200]}
  start: [0.216, -1.080, 0.796]
goal: {center: [-1.080, -1.080], size: [0.259, 0.259], yaw: -0.285, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.456, 0.432, 0.4]}, pose: [0.000, -1.512]}
  - {shape: {box: [0.432, 2.160, 0.4]}, pose: [-1.512, -0.216]}
  - {shape: {box: [0.432, 0.864, 0.4]}, pose: [-0.216, -0.864]}
  - {shape: {box: [0.864, 0.864, 0.4]}, pose: [1.296, -0.864]}
  - {shape: {box: [0.864, 0.432, 0.4]}, pose: [-0.432, -0.216]}
  - {shape: {box: [1.296, 0.432, 0.4]}, pose: [1.080, -0.216]}
  - {shape: {box: [0.864, 0.864, 0.4]}, pose: [1.296, 0.432]}
  - {shape: {box: [0.432, 0.432, 0.4]}, pose: [-0.216, 0.648]}
  - {shape: {box: [3.456, 0.864, 0.4]}, pose: [0.000, 1.296]}
