# yawed-maze_test_010: orientation test problem of `regrasp scenes --family yawed-maze --set test` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.024 rad is 1.712 rad from the start yaw 0.312 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 1000019: agent_radius=0.220 corridor=1.45 cell=0.638 shape=stick aspect=2 object=0.188x0.376 size=10 yaw=0.312 goal_yaw=2.024 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #..####..#
#   #........#
#   #.########
#   #..####..#
#   #........#
#   #.########
#   #..####..#
#   #........#
#   ##########
name: yawed-maze_test_010_2dof
bounds: [-3.190, -3.190, 3.190, 3.190]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.595, 0.319]
object:
  shape: {box: [0.188, 0.376, 0.200]}
  start: [-2.233, 1.595, 0.312]
goal: {center: [1.595, -0.319], size: [0.383, 0.383], yaw: 2.024, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.380, 0.638, 0.4]}, pose: [0.000, -2.871]}
  - {shape: {box: [0.638, 5.104, 0.4]}, pose: [-2.871, 0.000]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [2.871, -1.914]}
  - {shape: {box: [2.552, 0.638, 0.4]}, pose: [0.000, -1.595]}
  - {shape: {box: [5.104, 0.638, 0.4]}, pose: [0.638, -0.957]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [2.871, 0.000]}
  - {shape: {box: [2.552, 0.638, 0.4]}, pose: [0.000, 0.319]}
  - {shape: {box: [5.104, 0.638, 0.4]}, pose: [0.638, 0.957]}
  - {shape: {box: [0.638, 1.276, 0.4]}, pose: [2.871, 1.914]}
  - {shape: {box: [2.552, 0.638, 0.4]}, pose: [0.000, 2.233]}
  - {shape: {box: [6.380, 0.638, 0.4]}, pose: [0.000, 2.871]}
