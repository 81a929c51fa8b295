# maze_test2_023: generality test2 problem of `regrasp scenes --family maze --set test2`.
# maze seed 2000023: agent_radius=0.170 corridor=1.29 cell=0.439 shape=ell object=0.237x0.237 size=7
# Layout ('#' wall cell, '.' free):
#   #######
#   #..#..#
#   #..#..#
#   #.##.##
#   #..#..#
#   #.....#
#   #######
name: maze_test2_023
bounds: [-1.536, -1.536, 1.536, 1.536]
robot: robots/disc_agent_r170.urdf
agent_start: [0.878, 0.439]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.395}}
  start: [-0.878, 0.439]
goal: {center: [0.439, 0.439], size: [0.263, 0.263]}
obstacles:
  - {shape: {box: [3.073, 0.439, 0.4]}, pose: [0.000, -1.317]}
  - {shape: {box: [0.439, 2.195, 0.4]}, pose: [-1.317, 0.000]}
  - {shape: {box: [0.439, 0.878, 0.4]}, pose: [1.317, -0.658]}
  - {shape: {box: [0.439, 0.439, 0.4]}, pose: [0.000, -0.439]}
  - {shape: {box: [0.878, 0.439, 0.4]}, pose: [-0.220, 0.000]}
  - {shape: {box: [0.878, 0.439, 0.4]}, pose: [1.097, 0.000]}
  - {shape: {box: [0.439, 0.878, 0.4]}, pose: [0.000, 0.658]}
  - {shape: {box: [0.439, 0.878, 0.4]}, pose: [1.317, 0.658]}
  - {shape: {box: [3.073, 0.439, 0.4]}, pose: [0.000, 1.317]}
