# staircase_test2_025: generality test2 problem of `regrasp scenes --family staircase --set test2`.
# staircase seed 2000025: agent_radius=0.130 corridor=1.26 cell=0.328 shape=stick aspect=2 object=0.223x0.112 corners=1 run=2
# Layout ('#' wall cell, '.' free):
#   #########
#   ######..#
#   ######..#
#   ######.##
#   ######.##
#   #####..##
#   #......##
#   #..######
#   #########
name: staircase_test2_025
bounds: [-1.476, -1.476, 1.476, 1.476]
robot: robots/disc_agent_r130.urdf
agent_start: [-0.984, -0.656]
object:
  shape: {box: [0.223, 0.112, 0.200]}
  start: [-0.656, -0.656]
goal: {center: [0.656, 0.984], size: [0.197, 0.197]}
obstacles:
  - {shape: {box: [2.952, 0.328, 0.4]}, pose: [0.000, -1.312]}
  - {shape: {box: [0.328, 0.656, 0.4]}, pose: [-1.312, -0.820]}
  - {shape: {box: [1.968, 0.328, 0.4]}, pose: [0.492, -0.984]}
  - {shape: {box: [0.656, 1.312, 0.4]}, pose: [1.148, -0.164]}
  - {shape: {box: [1.640, 0.328, 0.4]}, pose: [-0.656, -0.328]}
  - {shape: {box: [1.968, 1.312, 0.4]}, pose: [-0.492, 0.492]}
  - {shape: {box: [0.328, 0.656, 0.4]}, pose: [1.312, 0.820]}
  - {shape: {box: [2.952, 0.328, 0.4]}, pose: [0.000, 1.312]}
