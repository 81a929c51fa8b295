# yawed-maze_test2_024: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.150 rad is 1.714 rad from the start yaw -2.419 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000047: agent_radius=0.190 corridor=1.43 cell=0.543 shape=cylinder object=0.358x0.358 size=10 yaw=-2.419 goal_yaw=2.150 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #..####..#
#   #........#
#   #.########
#   #..####..#
#   #........#
#   #.#####.##
#   #..#..#..#
#   #..#.....#
#   ##########
name: yawed-maze_test2_024_2dof
bounds: [-2.715, -2.715, 2.715, 2.715]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.901, -1.901]
object:
  shape: {cylinder: [0.179, 0.200]}
  start: [-0.272, 1.358, -2.419]
goal: {center: [-0.272, -1.901], size: [0.326, 0.326], yaw: 2.150, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.430, 0.543, 0.4]}, pose: [0.000, -2.444]}
  - {shape: {box: [0.543, 4.344, 0.4]}, pose: [-2.444, 0.000]}
  - {shape: {box: [0.543, 1.086, 0.4]}, pose: [-0.815, -1.629]}
  - {shape: {box: [0.543, 1.086, 0.4]}, pose: [2.443, -1.629]}
  - {shape: {box: [0.543, 0.543, 0.4]}, pose: [0.814, -1.358]}
  - {shape: {box: [2.715, 0.543, 0.4]}, pose: [-0.272, -0.815]}
  - {shape: {box: [1.086, 0.543, 0.4]}, pose: [2.172, -0.815]}
  - {shape: {box: [0.543, 1.086, 0.4]}, pose: [2.443, 0.000]}
  - {shape: {box: [2.172, 0.543, 0.4]}, pose: [0.000, 0.272]}
  - {shape: {box: [4.344, 0.543, 0.4]}, pose: [0.543, 0.814]}
  - {shape: {box: [0.543, 1.086, 0.4]}, pose: [2.443, 1.629]}
  - {shape: {box: [2.172, 0.543, 0.4]}, pose: [0.000, 1.900]}
  - {shape: {box: [5.430, 0.543, 0.4]}, pose: [0.000, 2.443]}
