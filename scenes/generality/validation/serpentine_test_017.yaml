# serpentine_test_017: generality test problem of `regrasp scenes --family serpentine --set test`.
# serpentine seed 1000017: agent_radius=0.170 corridor=1.48 cell=0.503 shape=stick aspect=2 object=0.307x0.154 corners=5 run=3
# Layout ('#' wall cell, '.' free):
#   ##########
#   #######..#
#   #######..#
#   #######.##
#   ######..##
#   #.......##
#   #..#######
#   #.########
#   #..#######
#   #.......##
#   ######..##
#   #######.##
#   ######..##
#   #.......##
#   #..#######
#   ##########
name: serpentine_test_017
bounds: [-2.515, -4.024, 2.515, 4.024]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.761, -2.766]
object:
  shape: {box: [0.307, 0.154, 0.200]}
  start: [-1.258, -2.766]
goal: {center: [1.257, 3.269], size: [0.302, 0.302]}
obstacles:
  - {shape: {box: [5.030, 0.503, 0.4]}, pose: [0.000, -3.772]}
  - {shape: {box: [0.503, 1.006, 0.4]}, pose: [-2.264, -3.018]}
  - {shape: {box: [3.521, 0.503, 0.4]}, pose: [0.754, -3.269]}
  - {shape: {box: [1.006, 2.515, 0.4]}, pose: [2.012, -1.760]}
  - {shape: {box: [3.018, 0.503, 0.4]}, pose: [-1.006, -2.264]}
  - {shape: {box: [3.521, 0.503, 0.4]}, pose: [-0.755, -1.760]}
  - {shape: {box: [3.018, 0.503, 0.4]}, pose: [-1.006, -1.257]}
  - {shape: {box: [0.503, 2.515, 0.4]}, pose: [-2.264, 0.252]}
  - {shape: {box: [3.521, 0.503, 0.4]}, pose: [0.754, -0.252]}
  - {shape: {box: [4.024, 0.503, 0.4]}, pose: [0.503, 0.252]}
  - {shape: {box: [3.521, 0.503, 0.4]}, pose: [0.754, 0.755]}
  - {shape: {box: [1.006, 1.509, 0.4]}, pose: [2.012, 1.761]}
  - {shape: {box: [3.018, 0.503, 0.4]}, pose: [-1.006, 1.761]}
  - {shape: {box: [3.521, 1.509, 0.4]}, pose: [-0.755, 2.766]}
  - {shape: {box: [0.503, 1.006, 0.4]}, pose: [2.264, 3.018]}
  - {shape: {box: [5.030, 0.503, 0.4]}, pose: [0.000, 3.772]}
