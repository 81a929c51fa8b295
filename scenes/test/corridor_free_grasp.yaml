# corridor_free_grasp: maze_dev_025 of the generality dev set (`regrasp scenes --family maze --set dev`),
# where none of the map's 24 anchored grasps of the L-shaped object gets it through the corridor
# (1.16 agent diameters wide): RMP's anchored search ends exhausted, its free_fallback solves it.
# maze seed 25: agent_radius=0.160 corridor=1.16 cell=0.371 shape=ell object=0.204x0.204 size=9
# Layout ('#' wall cell, '.' free):
#   #########
#   #########
#   #########
#   #..#..###
#   #..#..###
#   #.##.####
#   #..#..###
#   #.....###
#   #########
name: corridor_free_grasp
bounds: [-1.669, -1.669, 1.669, 1.669]
robot: ../generality/dev/robots/disc_agent_r160.urdf
agent_start: [-0.742, -0.742]
object:
  shape: {mesh: {file: ../generality/dev/meshes/ell.obj, scale: 0.34}}
  start: [0.000, -1.113]
goal: {center: [-1.113, 0.000], size: [0.223, 0.223]}
obstacles:
  - {shape: {box: [3.339, 0.371, 0.4]}, pose: [0.000, -1.484]}
  - {shape: {box: [0.371, 1.855, 0.4]}, pose: [-1.484, -0.371]}
  - {shape: {box: [1.113, 0.742, 0.4]}, pose: [1.113, -0.927]}
  - {shape: {box: [0.371, 0.371, 0.4]}, pose: [-0.371, -0.742]}
  - {shape: {box: [0.742, 0.371, 0.4]}, pose: [-0.556, -0.371]}
  - {shape: {box: [1.484, 0.371, 0.4]}, pose: [0.927, -0.371]}
  - {shape: {box: [0.371, 0.742, 0.4]}, pose: [-0.371, 0.185]}
  - {shape: {box: [1.113, 0.742, 0.4]}, pose: [1.113, 0.185]}
  - {shape: {box: [3.339, 1.113, 0.4]}, pose: [0.000, 1.113]}
