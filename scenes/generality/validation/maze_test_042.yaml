# maze_test_042: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000042: agent_radius=0.230 corridor=1.28 cell=0.589 shape=box object=0.295x0.295 size=11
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
name: maze_test_042
bounds: [-3.239, -3.239, 3.239, 3.239]
robot: robots/disc_agent_r230.urdf
agent_start: [0.589, -2.356]
object:
  shape: {box: [0.295, 0.295, 0.200]}
  start: [-2.356, -2.356]
goal: {center: [-0.589, 1.178], size: [0.353, 0.353]}
obstacles:
  - {shape: {box: [6.479, 0.589, 0.4]}, pose: [0.000, -2.945]}
  - {shape: {box: [0.589, 4.712, 0.4]}, pose: [-2.945, -0.294]}
  - {shape: {box: [1.178, 1.178, 0.4]}, pose: [2.651, -2.061]}
  - {shape: {box: [0.589, 0.589, 0.4]}, pose: [-1.178, -1.767]}
  - {shape: {box: [0.589, 0.589, 0.4]}, pose: [0.589, -1.767]}
  - {shape: {box: [1.178, 1.767, 0.4]}, pose: [-1.472, -0.589]}
  - {shape: {box: [3.534, 0.589, 0.4]}, pose: [1.473, -1.178]}
  - {shape: {box: [1.178, 1.178, 0.4]}, pose: [2.651, -0.294]}
  - {shape: {box: [0.589, 0.589, 0.4]}, pose: [0.589, 0.000]}
  - {shape: {box: [5.301, 0.589, 0.4]}, pose: [0.589, 0.589]}
  - {shape: {box: [1.178, 1.178, 0.4]}, pose: [2.651, 1.473]}
  - {shape: {box: [2.356, 0.589, 0.4]}, pose: [-0.294, 1.767]}
  - {shape: {box: [6.479, 1.178, 0.4]}, pose: [0.000, 2.651]}
