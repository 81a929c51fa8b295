# yawed-maze_dev_006: orientation dev problem of `regrasp scenes --family yawed-maze --set dev` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.780 rad is 1.338 rad from the start yaw -1.442 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 10: agent_radius=0.100 corridor=1.29 cell=0.258 shape=cylinder object=0.175x0.175 size=18 yaw=-1.442 goal_yaw=-2.780 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##################
#   ##################
#   ##################
#   #..#..#..#..#..###
#   #..#.....#.....###
#   #.##.##.##.#######
#   #.##.##.##..#..###
#   #.##.##.##.....###
#   #.##.##.#####.####
#   #..#..#..#..#.####
#   #.....#.....#.####
#   ##########.##.####
#   #..####..#..#..###
#   #........#.....###
#   #.#####.#####.####
#   #..#..#..####..###
#   #.....#........###
#   ##################
name: yawed-maze_dev_006_2dof
bounds: [-2.322, -2.322, 2.322, 2.322]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.677, -1.935]
object:
  shape: {cylinder: [0.087, 0.200]}
  start: [-1.935, -1.935, -1.442]
goal: {center: [-1.935, 1.161], size: [0.155, 0.155], yaw: -2.780, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.644, 0.258, 0.4]}, pose: [0.000, -2.193]}
  - {shape: {box: [0.258, 1.290, 0.4]}, pose: [-2.193, -1.419]}
  - {shape: {box: [0.258, 0.516, 0.4]}, pose: [-0.645, -1.806]}
  - {shape: {box: [0.774, 0.516, 0.4]}, pose: [1.935, -1.806]}
  - {shape: {box: [0.258, 0.258, 0.4]}, pose: [-1.419, -1.677]}
  - {shape: {box: [1.032, 0.258, 0.4]}, pose: [0.516, -1.677]}
  - {shape: {box: [1.290, 0.258, 0.4]}, pose: [-1.161, -1.419]}
  - {shape: {box: [1.290, 0.258, 0.4]}, pose: [0.387, -1.419]}
  - {shape: {box: [1.032, 0.258, 0.4]}, pose: [1.806, -1.419]}
  - {shape: {box: [0.258, 0.516, 0.4]}, pose: [0.129, -1.032]}
  - {shape: {box: [0.774, 0.516, 0.4]}, pose: [1.935, -1.032]}
  - {shape: {box: [1.032, 0.258, 0.4]}, pose: [-1.032, -0.903]}
  - {shape: {box: [0.258, 0.258, 0.4]}, pose: [0.903, -0.903]}
  - {shape: {box: [2.580, 0.258, 0.4]}, pose: [-1.032, -0.645]}
  - {shape: {box: [0.516, 0.258, 0.4]}, pose: [0.774, -0.645]}
  - {shape: {box: [1.032, 1.032, 0.4]}, pose: [1.806, -0.258]}
  - {shape: {box: [0.258, 2.064, 0.4]}, pose: [-2.193, 0.516]}
  - {shape: {box: [0.258, 0.516, 0.4]}, pose: [-0.645, -0.258]}
  - {shape: {box: [0.258, 0.516, 0.4]}, pose: [0.903, -0.258]}
  - {shape: {box: [0.258, 0.258, 0.4]}, pose: [-1.419, -0.129]}
  - {shape: {box: [0.258, 0.258, 0.4]}, pose: [0.129, -0.129]}
  - {shape: {box: [0.516, 1.032, 0.4]}, pose: [-1.548, 0.516]}
  - {shape: {box: [0.516, 1.032, 0.4]}, pose: [-0.774, 0.516]}
  - {shape: {box: [1.290, 0.258, 0.4]}, pose: [0.387, 0.129]}
  - {shape: {box: [0.516, 0.774, 0.4]}, pose: [0.000, 0.645]}
  - {shape: {box: [0.774, 0.516, 0.4]}, pose: [1.935, 0.516]}
  - {shape: {box: [0.258, 0.258, 0.4]}, pose: [0.903, 0.645]}
  - {shape: {box: [1.806, 0.258, 0.4]}, pose: [1.419, 0.903]}
  - {shape: {box: [0.258, 0.516, 0.4]}, pose: [-1.419, 1.290]}
  - {shape: {box: [0.258, 0.516, 0.4]}, pose: [0.129, 1.290]}
  - {shape: {box: [0.774, 0.516, 0.4]}, pose: [1.935, 1.290]}
  - {shape: {box: [0.258, 0.258, 0.4]}, pose: [-0.645, 1.419]}
  - {shape: {box: [0.258, 0.258, 0.4]}, pose: [0.903, 1.419]}
  - {shape: {box: [4.644, 0.774, 0.4]}, pose: [0.000, 1.935]}
