# yawed-maze_test2_026: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.25, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 2213296 nodes expanded)
# needs a turn: the goal yaw 0.388 rad is 2.257 rad from the start yaw -1.869 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000054: agent_radius=0.230 corridor=1.34 cell=0.616 shape=stick aspect=3 object=0.109x0.326 size=18 yaw=-1.869 goal_yaw=0.388 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##################
#   ##################
#   ##################
#   #..##########..###
#   #..............###
#   #.###########.####
#   #..####..#..#..###
#   #........#.....###
#   #.#####.##########
#   #.##..#..####..###
#   #.##..#........###
#   #.##.########.####
#   #.##..####..#..###
#   #.##........#..###
#   #.########.#######
#   #..#######..#..###
#   #..............###
#   ##################
name: yawed-maze_test2_026
bounds: [-5.544, -5.544, 5.544, 5.544]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [2.156, -4.620]
object:
  shape: {box: [0.109, 0.326, 0.200]}
  start: [-4.620, -2.772, -1.869]
goal: {center: [2.772, 2.772], size: [0.370, 0.370], yaw: 0.388, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [11.088, 0.616, 0.4]}, pose: [0.000, -5.236]}
  - {shape: {box: [0.616, 8.624, 0.4]}, pose: [-5.236, -0.616]}
  - {shape: {box: [1.848, 1.232, 0.4]}, pose: [4.620, -4.312]}
  - {shape: {box: [4.312, 0.616, 0.4]}, pose: [-1.540, -4.004]}
  - {shape: {box: [0.616, 0.616, 0.4]}, pose: [2.156, -4.004]}
  - {shape: {box: [4.928, 0.616, 0.4]}, pose: [-1.848, -3.388]}
  - {shape: {box: [4.312, 0.616, 0.4]}, pose: [3.388, -3.388]}
  - {shape: {box: [1.232, 3.080, 0.4]}, pose: [-3.696, -1.540]}
  - {shape: {box: [0.616, 1.232, 0.4]}, pose: [2.156, -2.464]}
  - {shape: {box: [1.848, 1.232, 0.4]}, pose: [4.620, -2.464]}
  - {shape: {box: [2.464, 0.616, 0.4]}, pose: [-0.616, -2.156]}
  - {shape: {box: [4.928, 0.616, 0.4]}, pose: [0.000, -1.540]}
  - {shape: {box: [2.464, 0.616, 0.4]}, pose: [4.312, -1.540]}
  - {shape: {box: [0.616, 1.232, 0.4]}, pose: [-1.540, -0.616]}
  - {shape: {box: [1.848, 1.232, 0.4]}, pose: [4.620, -0.616]}
  - {shape: {box: [2.464, 0.616, 0.4]}, pose: [1.232, -0.308]}
  - {shape: {box: [3.080, 0.616, 0.4]}, pose: [-2.772, 0.308]}
  - {shape: {box: [6.160, 0.616, 0.4]}, pose: [2.464, 0.308]}
  - {shape: {box: [0.616, 1.232, 0.4]}, pose: [0.308, 1.232]}
  - {shape: {box: [1.848, 1.232, 0.4]}, pose: [4.620, 1.232]}
  - {shape: {box: [2.464, 0.616, 0.4]}, pose: [-2.464, 1.540]}
  - {shape: {box: [0.616, 0.616, 0.4]}, pose: [2.156, 1.540]}
  - {shape: {box: [6.776, 0.616, 0.4]}, pose: [-0.924, 2.156]}
  - {shape: {box: [2.464, 0.616, 0.4]}, pose: [4.312, 2.156]}
  - {shape: {box: [1.848, 1.232, 0.4]}, pose: [4.620, 3.080]}
  - {shape: {box: [6.160, 0.616, 0.4]}, pose: [-0.616, 3.388]}
  - {shape: {box: [11.088, 1.848, 0.4]}, pose: [0.000, 4.620]}
