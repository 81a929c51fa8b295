# staircase_test2_043: generality test2 problem of `regrasp scenes --family staircase --set test2`.
# staircase seed 2000043: agent_radius=0.160 corridor=1.35 cell=0.432 shape=box object=0.181x0.181 corners=2 run=1
# Layout ('#' wall cell, '.' free):
#   ###########
#   ########..#
#   #####.....#
#   #####..####
#   #####.#####
#   ####..#####
#   #.....#####
#   #..########
#   ###########
name: staircase_test2_043
bounds: [-2.376, -1.944, 2.376, 1.944]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.296, -1.296]
object:
  shape: {box: [0.181, 0.181, 0.200]}
  start: [-1.296, -0.864]
goal: {center: [1.728, 0.864], size: [0.259, 0.259]}
obstacles:
  - {shape: {box: [4.752, 0.432, 0.4]}, pose: [0.000, -1.728]}
  - {shape: {box: [0.432, 0.864, 0.4]}, pose: [-2.160, -1.080]}
  - {shape: {box: [3.456, 0.432, 0.4]}, pose: [0.648, -1.296]}
  - {shape: {box: [2.160, 1.296, 0.4]}, pose: [1.296, -0.432]}
  - {shape: {box: [1.728, 0.432, 0.4]}, pose: [-1.512, -0.432]}
  - {shape: {box: [2.160, 1.296, 0.4]}, pose: [-1.296, 0.432]}
  - {shape: {box: [1.728, 0.432, 0.4]}, pose: [1.512, 0.432]}
  - {shape: {box: [0.432, 0.864, 0.4]}, pose: [2.160, 1.080]}
  - {shape: {box: [3.456, 0.432, 0.4]}, pose: [-0.648, 1.296]}
  - {shape: {box: [4.752, 0.432, 0.4]}, pose: [0.000, 1.728]}
