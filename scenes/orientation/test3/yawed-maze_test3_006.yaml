# yawed-maze_test3_006: orientation test3 problem of `regrasp scenes --family yawed-maze --set test3` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 90deg, 123 yaw step(s) of 2.5 deg (grid 0.020 m, 248384 nodes expanded)
# needs a turn: the goal yaw 1.047 rad is 2.640 rad from the start yaw -1.593 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 3000009: agent_radius=0.140 corridor=1.19 cell=0.333 shape=cylinder object=0.183x0.183 size=14 yaw=-1.593 goal_yaw=1.047 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##############
#   ##############
#   #..#..#..#..##
#   #.....#.....##
#   #.##.##.######
#   #.##.##..#..##
#   #.##.##.....##
#   #.##.#####.###
#   #.##.##..#..##
#   #.##.##.....##
#   #.##.##.##.###
#   #..#..#..#..##
#   #..#.....#..##
#   ##############
name: yawed-maze_test3_006
bounds: [-2.331, -2.331, 2.331, 2.331]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [1.499, 0.500]
object:
  shape: {cylinder: [0.091, 0.200]}
  start: [1.166, -1.831, -1.593]
goal: {center: [1.166, 1.166], size: [0.200, 0.200], yaw: 1.047, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.662, 0.333, 0.4]}, pose: [0.000, -2.164]}
  - {shape: {box: [0.333, 3.663, 0.4]}, pose: [-2.164, -0.166]}
  - {shape: {box: [0.333, 0.666, 0.4]}, pose: [-1.165, -1.665]}
  - {shape: {box: [0.333, 0.666, 0.4]}, pose: [0.833, -1.665]}
  - {shape: {box: [0.666, 0.666, 0.4]}, pose: [1.998, -1.665]}
  - {shape: {box: [0.333, 0.333, 0.4]}, pose: [-0.166, -1.498]}
  - {shape: {box: [0.666, 2.331, 0.4]}, pose: [-1.332, -0.166]}
  - {shape: {box: [0.666, 0.999, 0.4]}, pose: [-0.333, -0.832]}
  - {shape: {box: [0.666, 0.333, 0.4]}, pose: [0.666, -1.165]}
  - {shape: {box: [0.999, 0.333, 0.4]}, pose: [1.832, -1.165]}
  - {shape: {box: [0.666, 0.666, 0.4]}, pose: [1.998, -0.666]}
  - {shape: {box: [0.333, 0.333, 0.4]}, pose: [0.833, -0.499]}
  - {shape: {box: [1.665, 0.333, 0.4]}, pose: [0.167, -0.166]}
  - {shape: {box: [0.999, 0.333, 0.4]}, pose: [1.832, -0.166]}
  - {shape: {box: [0.666, 0.999, 0.4]}, pose: [-0.333, 0.500]}
  - {shape: {box: [0.666, 0.666, 0.4]}, pose: [1.998, 0.333]}
  - {shape: {box: [0.333, 0.333, 0.4]}, pose: [0.833, 0.500]}
  - {shape: {box: [1.998, 0.333, 0.4]}, pose: [1.332, 0.833]}
  - {shape: {box: [0.333, 0.666, 0.4]}, pose: [-0.166, 1.332]}
  - {shape: {box: [0.666, 0.666, 0.4]}, pose: [1.998, 1.332]}
  - {shape: {box: [0.333, 0.333, 0.4]}, pose: [-1.165, 1.499]}
  - {shape: {box: [0.333, 0.333, 0.4]}, pose: [0.833, 1.499]}
  - {shape: {box: [4.662, 0.666, 0.4]}, pose: [0.000, 1.998]}
