# maze_test_008: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000008: agent_radius=0.190 corridor=1.26 cell=0.479 shape=ell object=0.206x0.206 size=8
# Layout ('#' wall cell, '.' free):
#   ########
#   ########
#   #..#..##
#   #.....##
#   #.######
#   #..#..##
#   #.....##
#   ########
name: maze_test_008
bounds: [-1.916, -1.916, 1.916, 1.916]
robot: robots/disc_agent_r190.urdf
agent_start: [0.719, -0.718]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.343333}}
  start: [-1.198, 0.240]
goal: {center: [0.240, -1.198], size: [0.287, 0.287]}
obstacles:
  - {shape: {box: [3.832, 0.479, 0.4]}, pose: [0.000, -1.676]}
  - {shape: {box: [0.479, 2.395, 0.4]}, pose: [-1.676, -0.240]}
  - {shape: {box: [0.958, 0.958, 0.4]}, pose: [1.437, -0.958]}
  - {shape: {box: [0.479, 0.479, 0.4]}, pose: [-0.240, -0.718]}
  - {shape: {box: [2.874, 0.479, 0.4]}, pose: [0.479, -0.240]}
  - {shape: {box: [0.958, 0.958, 0.4]}, pose: [1.437, 0.479]}
  - {shape: {box: [0.479, 0.479, 0.4]}, pose: [-0.240, 0.719]}
  - {shape: {box: [3.832, 0.958, 0.4]}, pose: [0.000, 1.437]}
