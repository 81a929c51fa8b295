# yawed-maze_test3_009: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.309 rad is 0.690 rad from the start yaw -0.999 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000017: agent_radius=0.210 corridor=1.33 cell=0.559 shape=cylinder object=0.302x0.302 size=7 yaw=-0.999 goal_yaw=-0.309 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   #######
#   #..#..#
#   #.....#
#   #.##.##
#   #..#..#
#   #..#..#
#   #######
name: yawed-maze_test3_009_2dof
bounds: [-1.957, -1.957, 1.957, 1.957]
robot: robots/disc_agent_r210.urdf
agent_start: [-0.559, -1.118]
object:
  shape: {cylinder: [0.151, 0.200]}
  start: [0.559, -1.118, -0.999]
goal: {center: [-1.118, -1.118], size: [0.335, 0.335], yaw: -0.309, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.913, 0.559, 0.4]}, pose: [0.000, -1.677]}
  - {shape: {box: [0.559, 2.795, 0.4]}, pose: [-1.677, 0.000]}
  - {shape: {box: [0.559, 1.118, 0.4]}, pose: [0.000, -0.839]}
  - {shape: {box: [0.559, 1.118, 0.4]}, pose: [1.677, -0.839]}
  - {shape: {box: [1.118, 0.559, 0.4]}, pose: [-0.280, 0.000]}
  - {shape: {box: [1.118, 0.559, 0.4]}, pose: [1.397, 0.000]}
  - {shape: {box: [0.559, 1.118, 0.4]}, pose: [1.677, 0.839]}
  - {shape: {box: [0.559, 0.559, 0.4]}, pose: [0.000, 1.118]}
  - {shape: {box: [3.913, 0.559, 0.4]}, pose: [0.000, 1.677]}
