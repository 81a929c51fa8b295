# maze_test_009: generality test problem of `regrasp scenes --family maze --set test`.
# maze seed 1000009: agent_radius=0.200 corridor=1.49 cell=0.596 shape=stick aspect=2 object=0.399x0.200 size=12
# Layout ('#' wall cell, '.' free):
#   ############
#   ############
#   ############
#   #..#..#..###
#   #........###
#   #.##.#######
#   #.##..#..###
#   #.##.....###
#   #.#####.####
#   #..#..#..###
#   #..#.....###
#   ############
name: maze_test_009
bounds: [-3.576, -3.576, 3.576, 3.576]
robot: robots/disc_agent_r200.urdf
agent_start: [0.298, -0.894]
object:
  shape: {box: [0.399, 0.200, 0.200]}
  start: [-2.682, 0.894]
goal: {center: [0.894, -2.682], size: [0.358, 0.358]}
obstacles:
  - {shape: {box: [7.152, 0.596, 0.4]}, pose: [0.000, -3.278]}
  - {shape: {box: [0.596, 4.768, 0.4]}, pose: [-3.278, -0.596]}
  - {shape: {box: [0.596, 1.192, 0.4]}, pose: [-1.490, -2.384]}
  - {shape: {box: [1.788, 1.192, 0.4]}, pose: [2.682, -2.384]}
  - {shape: {box: [0.596, 0.596, 0.4]}, pose: [0.298, -2.086]}
  - {shape: {box: [2.980, 0.596, 0.4]}, pose: [-0.894, -1.490]}
  - {shape: {box: [2.384, 0.596, 0.4]}, pose: [2.384, -1.490]}
  - {shape: {box: [1.192, 1.788, 0.4]}, pose: [-1.788, -0.298]}
  - {shape: {box: [1.788, 1.192, 0.4]}, pose: [2.682, -0.596]}
  - {shape: {box: [0.596, 0.596, 0.4]}, pose: [0.298, -0.298]}
  - {shape: {box: [4.172, 0.596, 0.4]}, pose: [1.490, 0.298]}
  - {shape: {box: [1.788, 1.192, 0.4]}, pose: [2.682, 1.192]}
  - {shape: {box: [0.596, 0.596, 0.4]}, pose: [-1.490, 1.490]}
  - {shape: {box: [0.596, 0.596, 0.4]}, pose: [0.298, 1.490]}
  - {shape: {box: [7.152, 1.788, 0.4]}, pose: [0.000, 2.682]}
