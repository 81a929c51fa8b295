# yawed-maze_test3_029: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.648 rad is 1.287 rad from the start yaw 2.348 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000049: agent_radius=0.120 corridor=1.45 cell=0.348 shape=cylinder object=0.226x0.226 size=12 yaw=2.348 goal_yaw=-2.648 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..#..#..###
#   #.....#..###
#   #.#####.####
#   #..#..#.####
#   #.....#.####
#   #.##.##.####
#   #..#..#..###
#   #..#.....###
#   ############
name: yawed-maze_test3_029_2dof
bounds: [-2.088, -2.088, 2.088, 2.088]
robot: robots/disc_agent_r120.urdf
agent_start: [0.174, -1.566]
object:
  shape: {cylinder: [0.113, 0.200]}
  start: [0.522, -0.522, 2.348]
goal: {center: [-1.566, 0.522], size: [0.209, 0.209], yaw: -2.648, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.176, 0.348, 0.4]}, pose: [0.000, -1.914]}
  - {shape: {box: [0.348, 2.784, 0.4]}, pose: [-1.914, -0.348]}
  - {shape: {box: [0.348, 0.696, 0.4]}, pose: [-0.870, -1.392]}
  - {shape: {box: [1.044, 0.696, 0.4]}, pose: [1.566, -1.392]}
  - {shape: {box: [0.348, 0.348, 0.4]}, pose: [0.174, -1.218]}
  - {shape: {box: [0.696, 0.348, 0.4]}, pose: [-1.044, -0.870]}
  - {shape: {box: [0.696, 0.348, 0.4]}, pose: [0.000, -0.870]}
  - {shape: {box: [1.392, 1.392, 0.4]}, pose: [1.392, -0.348]}
  - {shape: {box: [0.348, 0.696, 0.4]}, pose: [0.174, -0.348]}
  - {shape: {box: [0.348, 0.348, 0.4]}, pose: [-0.870, -0.174]}
  - {shape: {box: [1.740, 0.348, 0.4]}, pose: [-0.522, 0.174]}
  - {shape: {box: [0.348, 0.696, 0.4]}, pose: [0.174, 0.696]}
  - {shape: {box: [1.044, 0.696, 0.4]}, pose: [1.566, 0.696]}
  - {shape: {box: [0.348, 0.348, 0.4]}, pose: [-0.870, 0.870]}
  - {shape: {box: [4.176, 1.044, 0.4]}, pose: [0.000, 1.566]}
