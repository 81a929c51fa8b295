# maze_test2_031: generality test2 problem of `regrasp scenes --family maze --set test2`.
# maze seed 2000031: agent_radius=0.140 corridor=1.39 cell=0.389 shape=ell object=0.179x0.179 size=11
# Layout ('#' wall cell, '.' free):
#   ###########
#   ###########
#   #..#..#..##
#   #..#.....##
#   #.#####.###
#   #..####..##
#   #........##
#   #######.###
#   #..####..##
#   #........##
#   ###########
name: maze_test2_031
bounds: [-2.139, -2.139, 2.139, 2.139]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.556, 0.389]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.298333}}
  start: [-0.389, -1.556]
goal: {center: [-1.556, 0.778], size: [0.233, 0.233]}
obstacles:
  - {shape: {box: [4.279, 0.389, 0.4]}, pose: [0.000, -1.945]}
  - {shape: {box: [0.389, 0.778, 0.4]}, pose: [-1.945, -1.361]}
  - {shape: {box: [0.778, 0.778, 0.4]}, pose: [1.751, -1.361]}
  - {shape: {box: [1.556, 0.389, 0.4]}, pose: [-0.194, -1.167]}
  - {shape: {box: [2.723, 0.389, 0.4]}, pose: [-0.778, -0.778]}
  - {shape: {box: [1.167, 0.389, 0.4]}, pose: [1.556, -0.778]}
  - {shape: {box: [0.389, 1.945, 0.4]}, pose: [-1.945, 0.389]}
  - {shape: {box: [0.778, 0.778, 0.4]}, pose: [1.751, -0.194]}
  - {shape: {box: [1.556, 0.389, 0.4]}, pose: [-0.194, 0.000]}
  - {shape: {box: [1.945, 0.389, 0.4]}, pose: [-0.389, 0.389]}
  - {shape: {box: [1.167, 0.389, 0.4]}, pose: [1.556, 0.389]}
  - {shape: {box: [0.389, 0.778, 0.4]}, pose: [-0.778, 0.973]}
  - {shape: {box: [0.778, 0.778, 0.4]}, pose: [1.751, 0.973]}
  - {shape: {box: [0.389, 0.389, 0.4]}, pose: [0.389, 1.167]}
  - {shape: {box: [4.279, 0.778, 0.4]}, pose: [0.000, 1.751]}
