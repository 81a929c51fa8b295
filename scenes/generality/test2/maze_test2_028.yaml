# maze_test2_028: generality test2 problem of `regrasp scenes --family maze --set test2`.
# maze seed 2000028: agent_radius=0.250 corridor=1.22 cell=0.610 shape=ell object=0.415x0.415 size=11
# Layout ('#' wall cell, '.' free):
#   ###########
#   ###########
#   #..####..##
#   #........##
#   #.#########
#   #.##..#..##
#   #.##.....##
#   #.##.######
#   #..#..#..##
#   #........##
#   ###########
name: maze_test2_028
bounds: [-3.355, -3.355, 3.355, 3.355]
robot: robots/disc_agent_r250.urdf
agent_start: [-1.830, -2.440]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.691667}}
  start: [-2.440, 1.220]
goal: {center: [-0.610, -0.610], size: [0.366, 0.366]}
obstacles:
  - {shape: {box: [6.710, 0.610, 0.4]}, pose: [0.000, -3.050]}
  - {shape: {box: [0.610, 4.880, 0.4]}, pose: [-3.050, -0.305]}
  - {shape: {box: [1.220, 1.220, 0.4]}, pose: [2.745, -2.135]}
  - {shape: {box: [0.610, 0.610, 0.4]}, pose: [-1.220, -1.830]}
  - {shape: {box: [0.610, 0.610, 0.4]}, pose: [0.610, -1.830]}
  - {shape: {box: [1.220, 1.830, 0.4]}, pose: [-1.525, -0.610]}
  - {shape: {box: [3.660, 0.610, 0.4]}, pose: [1.525, -1.220]}
  - {shape: {box: [1.220, 1.220, 0.4]}, pose: [2.745, -0.305]}
  - {shape: {box: [0.610, 0.610, 0.4]}, pose: [0.610, 0.000]}
  - {shape: {box: [5.490, 0.610, 0.4]}, pose: [0.610, 0.610]}
  - {shape: {box: [1.220, 1.220, 0.4]}, pose: [2.745, 1.525]}
  - {shape: {box: [2.440, 0.610, 0.4]}, pose: [-0.305, 1.830]}
  - {shape: {box: [6.710, 1.220, 0.4]}, pose: [0.000, 2.745]}
