# yawed-maze_test2_028: orientation test2 problem of `regrasp scenes --family yawed-maze --set test2` (the maze family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 135deg, 93 yaw step(s) of 2.5 deg (grid 0.020 m, 146826 nodes expanded)
# needs a turn: the goal yaw 0.183 rad is 2.337 rad from the start yaw -2.154 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-maze seed 2000060: agent_radius=0.110 corridor=1.21 cell=0.266 shape=cylinder object=0.114x0.114 size=18 yaw=-2.154 goal_yaw=0.183 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##################
#   ##################
#   ##################
#   #..#..#..####..###
#   #.....#........###
#   #.##.########.####
#   #..#..####..#.####
#   #..#........#.####
#   ####.########.####
#   #..#..#..#..#.####
#   #.....#.....#.####
#   #.#####.##.##.####
#   #..#..#.##..#..###
#   #.....#.##.....###
#   #.##.##.##########
#   #..#..#..####..###
#   #..#...........###
#   ##################
name: yawed-maze_test2_028
bounds: [-2.394, -2.394, 2.394, 2.394]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-0.931, 1.197]
object:
  shape: {cylinder: [0.057, 0.200]}
  start: [0.399, -1.197, -2.154]
goal: {center: [-0.399, -1.995], size: [0.160, 0.160], yaw: 0.183, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.788, 0.266, 0.4]}, pose: [0.000, -2.261]}
  - {shape: {box: [0.266, 2.128, 0.4]}, pose: [-2.261, -1.064]}
  - {shape: {box: [0.266, 0.532, 0.4]}, pose: [-1.463, -1.862]}
  - {shape: {box: [0.798, 0.532, 0.4]}, pose: [1.995, -1.862]}
  - {shape: {box: [0.266, 0.266, 0.4]}, pose: [-0.665, -1.729]}
  - {shape: {box: [1.064, 0.266, 0.4]}, pose: [0.532, -1.729]}
  - {shape: {box: [0.532, 0.266, 0.4]}, pose: [-1.596, -1.463]}
  - {shape: {box: [0.532, 0.266, 0.4]}, pose: [-0.798, -1.463]}
  - {shape: {box: [2.660, 0.266, 0.4]}, pose: [1.064, -1.463]}
  - {shape: {box: [0.266, 0.532, 0.4]}, pose: [-0.665, -1.064]}
  - {shape: {box: [0.532, 0.798, 0.4]}, pose: [0.000, -0.931]}
  - {shape: {box: [0.798, 0.532, 0.4]}, pose: [1.995, -1.064]}
  - {shape: {box: [0.266, 0.266, 0.4]}, pose: [-1.463, -0.931]}
  - {shape: {box: [0.266, 0.266, 0.4]}, pose: [0.931, -0.931]}
  - {shape: {box: [1.330, 0.266, 0.4]}, pose: [-1.197, -0.665]}
  - {shape: {box: [0.532, 0.266, 0.4]}, pose: [0.798, -0.665]}
  - {shape: {box: [1.064, 1.862, 0.4]}, pose: [1.862, 0.133]}
  - {shape: {box: [0.266, 0.532, 0.4]}, pose: [-0.665, -0.266]}
  - {shape: {box: [0.266, 0.532, 0.4]}, pose: [0.931, -0.266]}
  - {shape: {box: [0.266, 0.266, 0.4]}, pose: [-1.463, -0.133]}
  - {shape: {box: [0.266, 0.266, 0.4]}, pose: [0.133, -0.133]}
  - {shape: {box: [1.064, 0.266, 0.4]}, pose: [-1.862, 0.133]}
  - {shape: {box: [2.128, 0.266, 0.4]}, pose: [0.000, 0.133]}
  - {shape: {box: [0.266, 1.330, 0.4]}, pose: [-2.261, 0.931]}
  - {shape: {box: [0.266, 0.532, 0.4]}, pose: [-1.463, 0.532]}
  - {shape: {box: [0.266, 0.532, 0.4]}, pose: [0.931, 0.532]}
  - {shape: {box: [1.064, 0.266, 0.4]}, pose: [-0.266, 0.665]}
  - {shape: {box: [0.532, 0.266, 0.4]}, pose: [-1.596, 0.931]}
  - {shape: {box: [2.128, 0.266, 0.4]}, pose: [0.000, 0.931]}
  - {shape: {box: [0.266, 0.532, 0.4]}, pose: [-0.665, 1.330]}
  - {shape: {box: [0.798, 0.532, 0.4]}, pose: [1.995, 1.330]}
  - {shape: {box: [0.266, 0.266, 0.4]}, pose: [-1.463, 1.463]}
  - {shape: {box: [1.064, 0.266, 0.4]}, pose: [0.532, 1.463]}
  - {shape: {box: [4.788, 0.798, 0.4]}, pose: [0.000, 1.995]}
