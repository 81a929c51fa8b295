# yawed-maze_test_003: orientation test problem of `regrasp scenes --family yawed-maze --set test` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 90deg, 79 yaw step(s) of 2.5 deg (grid 0.020 m, 197827 nodes expanded)
# needs a turn: the goal yaw 0.483 rad is 1.701 rad from the start yaw -1.218 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 1000004: agent_radius=0.200 corridor=1.21 cell=0.484 shape=cylinder object=0.300x0.300 size=14 yaw=-1.218 goal_yaw=0.483 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   ##############
#   #..#..#..#..##
#   #.....#.....##
#   #.##.#####.###
#   #..#.##..#..##
#   #..#.##.....##
#   ####.##.######
#   #..#..#..#..##
#   #.....#.....##
#   #.########.###
#   #..#######..##
#   #...........##
#   ##############
name: yawed-maze_test_003
bounds: [-3.388, -3.388, 3.388, 3.388]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [1.694, 0.242]
object:
  shape: {cylinder: [0.150, 0.200]}
  start: [-2.662, 0.242, -1.218]
goal: {center: [-1.210, -1.210], size: [0.290, 0.290], yaw: 0.483, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [6.776, 0.484, 0.4]}, pose: [0.000, -3.146]}
  - {shape: {box: [0.484, 2.420, 0.4]}, pose: [-3.146, -1.694]}
  - {shape: {box: [0.968, 0.968, 0.4]}, pose: [2.904, -2.420]}
  - {shape: {box: [3.388, 0.484, 0.4]}, pose: [-0.242, -2.178]}
  - {shape: {box: [3.872, 0.484, 0.4]}, pose: [-0.484, -1.694]}
  - {shape: {box: [1.452, 0.484, 0.4]}, pose: [2.662, -1.694]}
  - {shape: {box: [0.484, 0.968, 0.4]}, pose: [-0.242, -0.968]}
  - {shape: {box: [0.968, 0.968, 0.4]}, pose: [2.904, -0.968]}
  - {shape: {box: [0.484, 0.484, 0.4]}, pose: [-1.694, -0.726]}
  - {shape: {box: [0.484, 0.484, 0.4]}, pose: [1.210, -0.726]}
  - {shape: {box: [1.936, 0.484, 0.4]}, pose: [-2.420, -0.242]}
  - {shape: {box: [0.968, 1.452, 0.4]}, pose: [-0.484, 0.242]}
  - {shape: {box: [2.904, 0.484, 0.4]}, pose: [1.936, -0.242]}
  - {shape: {box: [0.484, 2.420, 0.4]}, pose: [-3.146, 1.210]}
  - {shape: {box: [0.484, 0.968, 0.4]}, pose: [-1.694, 0.484]}
  - {shape: {box: [0.968, 0.968, 0.4]}, pose: [2.904, 0.484]}
  - {shape: {box: [0.484, 0.484, 0.4]}, pose: [1.210, 0.726]}
  - {shape: {box: [0.968, 0.484, 0.4]}, pose: [-1.936, 1.210]}
  - {shape: {box: [2.420, 0.484, 0.4]}, pose: [0.242, 1.210]}
  - {shape: {box: [1.452, 0.484, 0.4]}, pose: [2.662, 1.210]}
  - {shape: {box: [0.484, 0.968, 0.4]}, pose: [-0.242, 1.936]}
  - {shape: {box: [0.968, 0.968, 0.4]}, pose: [2.904, 1.936]}
  - {shape: {box: [0.484, 0.484, 0.4]}, pose: [-1.694, 2.178]}
  - {shape: {box: [0.484, 0.484, 0.4]}, pose: [1.210, 2.178]}
  - {shape: {box: [6.776, 0.968, 0.4]}, pose: [0.000, 2.904]}
