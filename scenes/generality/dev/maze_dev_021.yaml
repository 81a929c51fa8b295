# maze_dev_021: generality dev problem of `regrasp scenes --family maze --set dev`.
# maze seed 21: agent_radius=0.140 corridor=1.47 cell=0.412 shape=box object=0.268x0.268 size=8
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #.....##
#   #.##.###
#   #..#..##
#   #..#..##
#   ########
name: maze_dev_021
bounds: [-1.648, -1.648, 1.648, 1.648]
robot: robots/disc_agent_r140.urdf
agent_start: [0.206, -0.618]
object:
  shape: {box: [0.268, 0.268, 0.200]}
  start: [0.206, -1.030]
goal: {center: [-1.030, -1.030], size: [0.247, 0.247]}
obstacles:
  - {shape: {box: [3.296, 0.412, 0.4]}, pose: [0.000, -1.442]}
  - {shape: {box: [0.412, 2.060, 0.4]}, pose: [-1.442, -0.206]}
  - {shape: {box: [0.412, 0.824, 0.4]}, pose: [-0.206, -0.824]}
  - {shape: {box: [0.824, 0.824, 0.4]}, pose: [1.236, -0.824]}
  - {shape: {box: [0.824, 0.412, 0.4]}, pose: [-0.412, -0.206]}
  - {shape: {box: [1.236, 0.412, 0.4]}, pose: [1.030, -0.206]}
  - {shape: {box: [0.824, 0.824, 0.4]}, pose: [1.236, 0.412]}
  - {shape: {box: [0.412, 0.412, 0.4]}, pose: [-0.206, 0.618]}
  - {shape: {box: [3.296, 0.824, 0.4]}, pose: [0.000, 1.236]}
