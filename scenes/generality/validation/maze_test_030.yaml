# maze_test_030: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000030: agent_radius=0.130 corridor=1.46 cell=0.380 shape=cylinder object=0.217x0.217 size=12
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..#..#..###
#   #.....#..###
#   #.##.##.####
#   #.##..#..###
#   #.##.....###
#   #.#####.####
#   #..#..#..###
#   #..#.....###
#   ############
name: maze_test_030
bounds: [-2.280, -2.280, 2.280, 2.280]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.190, -0.190]
object:
  shape: {cylinder: [0.108, 0.200]}
  start: [0.570, -0.570]
goal: {center: [-1.710, 0.570], size: [0.228, 0.228]}
obstacles:
  - {shape: {box: [4.560, 0.380, 0.4]}, pose: [0.000, -2.090]}
  - {shape: {box: [0.380, 3.040, 0.4]}, pose: [-2.090, -0.380]}
  - {shape: {box: [0.380, 0.760, 0.4]}, pose: [-0.950, -1.520]}
  - {shape: {box: [1.140, 0.760, 0.4]}, pose: [1.710, -1.520]}
  - {shape: {box: [0.380, 0.380, 0.4]}, pose: [0.190, -1.330]}
  - {shape: {box: [1.900, 0.380, 0.4]}, pose: [-0.570, -0.950]}
  - {shape: {box: [1.520, 0.380, 0.4]}, pose: [1.520, -0.950]}
  - {shape: {box: [0.760, 1.140, 0.4]}, pose: [-1.140, -0.190]}
  - {shape: {box: [1.140, 0.760, 0.4]}, pose: [1.710, -0.380]}
  - {shape: {box: [0.380, 0.380, 0.4]}, pose: [0.190, -0.190]}
  - {shape: {box: [0.760, 0.380, 0.4]}, pose: [0.000, 0.190]}
  - {shape: {box: [1.520, 0.380, 0.4]}, pose: [1.520, 0.190]}
  - {shape: {box: [0.380, 0.760, 0.4]}, pose: [0.190, 0.760]}
  - {shape: {box: [1.140, 0.760, 0.4]}, pose: [1.710, 0.760]}
  - {shape: {box: [0.380, 0.380, 0.4]}, pose: [-0.950, 0.950]}
  - {shape: {box: [4.560, 1.140, 0.4]}, pose: [0.000, 1.710]}
