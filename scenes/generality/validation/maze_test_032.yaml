# maze_test_032: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000032: agent_radius=0.100 corridor=1.45 cell=0.290 shape=ell object=0.148x0.148 size=7
# Layout ('#' wall cell, '.' free):
#   #######
#   #..#..#
#   #..#..#
#   #.##.##
#   #..#..#
#   #.....#
#   #######
name: maze_test_032
bounds: [-1.015, -1.015, 1.015, 1.015]
robot: robots/disc_agent_r100.urdf
agent_start: [0.290, 0.000]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.246667}}
  start: [0.290, -0.580]
goal: {center: [-0.580, 0.290], size: [0.174, 0.174]}
obstacles:
  - {shape: {box: [2.030, 0.290, 0.4]}, pose: [0.000, -0.870]}
  - {shape: {box: [0.290, 1.450, 0.4]}, pose: [-0.870, 0.000]}
  - {shape: {box: [0.290, 0.580, 0.4]}, pose: [0.870, -0.435]}
  - {shape: {box: [0.290, 0.290, 0.4]}, pose: [0.000, -0.290]}
  - {shape: {box: [0.580, 0.290, 0.4]}, pose: [-0.145, 0.000]}
  - {shape: {box: [0.580, 0.290, 0.4]}, pose: [0.725, 0.000]}
  - {shape: {box: [0.290, 0.580, 0.4]}, pose: [0.000, 0.435]}
  - {shape: {box: [0.290, 0.580, 0.4]}, pose: [0.870, 0.435]}
  - {shape: {box: [2.030, 0.290, 0.4]}, pose: [0.000, 0.870]}
