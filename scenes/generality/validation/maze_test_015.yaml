# maze_test_015: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000015: agent_radius=0.100 corridor=1.16 cell=0.232 shape=ell object=0.130x0.130 size=10
# Layout ('#' wall cell, '.' free):
#   ##########
#   #..#..#..#
#   #.....#..#
#   #.##.##.##
#   #.##..#..#
#   #.##.....#
#   #.#####.##
#   #..#..#..#
#   #..#.....#
#   ##########
name: maze_test_015
bounds: [-1.160, -1.160, 1.160, 1.160]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.116, 0.116]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.216667}}
  start: [0.580, 0.580]
goal: {center: [-0.812, -0.812], size: [0.139, 0.139]}
obstacles:
  - {shape: {box: [2.320, 0.232, 0.4]}, pose: [0.000, -1.044]}
  - {shape: {box: [0.232, 1.856, 0.4]}, pose: [-1.044, 0.000]}
  - {shape: {box: [0.232, 0.464, 0.4]}, pose: [-0.348, -0.696]}
  - {shape: {box: [0.232, 0.464, 0.4]}, pose: [1.044, -0.696]}
  - {shape: {box: [0.232, 0.232, 0.4]}, pose: [0.348, -0.580]}
  - {shape: {box: [1.160, 0.232, 0.4]}, pose: [-0.116, -0.348]}
  - {shape: {box: [0.464, 0.232, 0.4]}, pose: [0.928, -0.348]}
  - {shape: {box: [0.464, 0.696, 0.4]}, pose: [-0.464, 0.116]}
  - {shape: {box: [0.232, 0.464, 0.4]}, pose: [1.044, 0.000]}
  - {shape: {box: [0.232, 0.232, 0.4]}, pose: [0.348, 0.116]}
  - {shape: {box: [0.464, 0.232, 0.4]}, pose: [0.232, 0.348]}
  - {shape: {box: [0.464, 0.232, 0.4]}, pose: [0.928, 0.348]}
  - {shape: {box: [0.232, 0.464, 0.4]}, pose: [0.348, 0.696]}
  - {shape: {box: [0.232, 0.464, 0.4]}, pose: [1.044, 0.696]}
  - {shape: {box: [0.232, 0.232, 0.4]}, pose: [-0.348, 0.812]}
  - {shape: {box: [2.320, 0.232, 0.4]}, pose: [0.000, 1.044]}
