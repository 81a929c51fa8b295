# maze_test2_049: generality test2 problem of `regrasp scenes --family maze --set test2`.
# maze seed 2000049: agent_radius=0.170 corridor=1.40 cell=0.476 shape=stick aspect=3 object=0.238x0.079 size=12
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..####..###
#   #........###
#   #.#####.####
#   #..#..#.####
#   #.....#.####
#   #.##.##.####
#   #..#..#..###
#   #..#..#..###
#   ############
name: maze_test2_049
bounds: [-2.856, -2.856, 2.856, 2.856]
robot: robots/disc_agent_r170.urdf
agent_start: [-0.238, -2.142]
object:
  shape: {box: [0.238, 0.079, 0.200]}
  start: [-0.714, 0.714]
goal: {center: [-0.714, -2.142], size: [0.286, 0.286]}
obstacles:
  - {shape: {box: [5.712, 0.476, 0.4]}, pose: [0.000, -2.618]}
  - {shape: {box: [0.476, 3.808, 0.4]}, pose: [-2.618, -0.476]}
  - {shape: {box: [0.476, 0.952, 0.4]}, pose: [-1.190, -1.904]}
  - {shape: {box: [0.476, 0.952, 0.4]}, pose: [0.238, -1.904]}
  - {shape: {box: [1.428, 0.952, 0.4]}, pose: [2.142, -1.904]}
  - {shape: {box: [0.952, 0.476, 0.4]}, pose: [-1.428, -1.190]}
  - {shape: {box: [0.952, 0.476, 0.4]}, pose: [0.000, -1.190]}
  - {shape: {box: [1.904, 1.904, 0.4]}, pose: [1.904, -0.476]}
  - {shape: {box: [0.476, 0.952, 0.4]}, pose: [0.238, -0.476]}
  - {shape: {box: [0.476, 0.476, 0.4]}, pose: [-1.190, -0.238]}
  - {shape: {box: [2.380, 0.476, 0.4]}, pose: [-0.714, 0.238]}
  - {shape: {box: [1.428, 0.952, 0.4]}, pose: [2.142, 0.952]}
  - {shape: {box: [1.904, 0.476, 0.4]}, pose: [-0.476, 1.190]}
  - {shape: {box: [5.712, 1.428, 0.4]}, pose: [0.000, 2.142]}
