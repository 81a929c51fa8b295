# yawed-maze_test3_024: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 180deg, 46 yaw step(s) of 2.5 deg (grid 0.020 m, 353687 nodes expanded)
# needs a turn: no
# yawed-maze seed 3000040: agent_radius=0.190 corridor=1.31 cell=0.498 shape=cylinder object=0.254x0.254 size=12 yaw=-3.053 goal_yaw=3.065 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..#..#..###
#   #..#..#..###
#   #.##.##.####
#   #.##..#..###
#   #.##.....###
#   #.#####.####
#   #..####..###
#   #........###
#   ############
name: yawed-maze_test3_024
bounds: [-2.988, -2.988, 2.988, 2.988]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-0.249, -0.249]
object:
  shape: {cylinder: [0.127, 0.200]}
  start: [-0.747, -2.241, -3.053]
goal: {center: [0.747, 0.747], size: [0.299, 0.299], yaw: 3.065, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.976, 0.498, 0.4]}, pose: [0.000, -2.739]}
  - {shape: {box: [0.498, 3.984, 0.4]}, pose: [-2.739, -0.498]}
  - {shape: {box: [1.494, 0.996, 0.4]}, pose: [2.241, -1.992]}
  - {shape: {box: [1.992, 0.498, 0.4]}, pose: [-0.498, -1.743]}
  - {shape: {box: [2.490, 0.498, 0.4]}, pose: [-0.747, -1.245]}
  - {shape: {box: [1.992, 0.498, 0.4]}, pose: [1.992, -1.245]}
  - {shape: {box: [0.996, 1.494, 0.4]}, pose: [-1.494, -0.249]}
  - {shape: {box: [1.494, 0.996, 0.4]}, pose: [2.241, -0.498]}
  - {shape: {box: [0.498, 0.498, 0.4]}, pose: [0.249, -0.249]}
  - {shape: {box: [0.996, 0.498, 0.4]}, pose: [0.000, 0.249]}
  - {shape: {box: [1.992, 0.498, 0.4]}, pose: [1.992, 0.249]}
  - {shape: {box: [0.498, 0.996, 0.4]}, pose: [-1.245, 0.996]}
  - {shape: {box: [0.498, 0.996, 0.4]}, pose: [0.249, 0.996]}
  - {shape: {box: [1.494, 0.996, 0.4]}, pose: [2.241, 0.996]}
  - {shape: {box: [5.976, 1.494, 0.4]}, pose: [0.000, 2.241]}
