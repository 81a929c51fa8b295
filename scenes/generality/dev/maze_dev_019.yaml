# maze_dev_019: generality dev problem of `regrasp scenes --family maze --set dev`.
# maze seed 19: agent_radius=0.110 corridor=1.21 cell=0.266 shape=ell object=0.168x0.168 size=8
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #..#..##
#   #.##.###
#   #..#..##
#   #.....##
#   ########
name: maze_dev_019
bounds: [-1.064, -1.064, 1.064, 1.064]
robot: robots/disc_agent_r110.urdf
agent_start: [0.133, 0.399]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.28}}
  start: [-0.665, -0.665]
goal: {center: [0.133, 0.133], size: [0.160, 0.160]}
obstacles:
  - {shape: {box: [2.128, 0.266, 0.4]}, pose: [0.000, -0.931]}
  - {shape: {box: [0.266, 1.330, 0.4]}, pose: [-0.931, -0.133]}
  - {shape: {box: [0.532, 0.532, 0.4]}, pose: [0.798, -0.532]}
  - {shape: {box: [0.266, 0.266, 0.4]}, pose: [-0.133, -0.399]}
  - {shape: {box: [0.532, 0.266, 0.4]}, pose: [-0.266, -0.133]}
  - {shape: {box: [0.798, 0.266, 0.4]}, pose: [0.665, -0.133]}
  - {shape: {box: [0.266, 0.532, 0.4]}, pose: [-0.133, 0.266]}
  - {shape: {box: [0.532, 0.532, 0.4]}, pose: [0.798, 0.266]}
  - {shape: {box: [2.128, 0.532, 0.4]}, pose: [0.000, 0.798]}
