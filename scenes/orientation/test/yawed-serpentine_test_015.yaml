# yawed-serpentine_test_015: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 268 yaw step(s) of 2.5 deg (grid 0.020 m, 308425 nodes expanded)
# needs a turn: the goal yaw 1.831 rad is 2.878 rad from the start yaw -1.047 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000020: agent_radius=0.110 corridor=1.40 cell=0.308 shape=box object=0.185x0.185 corners=10 run=5 yaw=-1.047 goal_yaw=1.831 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###########
#   #..########
#   #.........#
#   ########..#
#   #########.#
#   ########..#
#   #.........#
#   #..########
#   #.#########
#   #..########
#   #.........#
#   ########..#
#   #########.#
#   ########..#
#   #.........#
#   #..########
#   #.#########
#   #..########
#   #.........#
#   ########..#
#   #########.#
#   ########..#
#   #.........#
#   #..########
#   ###########
name: yawed-serpentine_test_015
bounds: [-1.694, -3.850, 1.694, 3.850]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-0.924, -3.388]
object:
  shape: {box: [0.185, 0.185, 0.200]}
  start: [-0.924, -3.080, -1.047]
goal: {center: [-1.232, 3.080], size: [0.185, 0.185], yaw: 1.831, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [3.388, 0.308, 0.4]}, pose: [0.000, -3.696]}
  - {shape: {box: [0.308, 0.616, 0.4]}, pose: [-1.540, -3.234]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [0.462, -3.388]}
  - {shape: {box: [0.308, 1.540, 0.4]}, pose: [1.540, -2.464]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [-0.462, -2.772]}
  - {shape: {box: [2.772, 0.308, 0.4]}, pose: [-0.308, -2.464]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [-0.462, -2.156]}
  - {shape: {box: [0.308, 1.540, 0.4]}, pose: [-1.540, -1.232]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [0.462, -1.540]}
  - {shape: {box: [2.772, 0.308, 0.4]}, pose: [0.308, -1.232]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [0.462, -0.924]}
  - {shape: {box: [0.308, 1.540, 0.4]}, pose: [1.540, 0.000]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [-0.462, -0.308]}
  - {shape: {box: [2.772, 0.308, 0.4]}, pose: [-0.308, 0.000]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [-0.462, 0.308]}
  - {shape: {box: [0.308, 1.540, 0.4]}, pose: [-1.540, 1.232]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [0.462, 0.924]}
  - {shape: {box: [2.772, 0.308, 0.4]}, pose: [0.308, 1.232]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [0.462, 1.540]}
  - {shape: {box: [0.308, 1.540, 0.4]}, pose: [1.540, 2.464]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [-0.462, 2.156]}
  - {shape: {box: [2.772, 0.308, 0.4]}, pose: [-0.308, 2.464]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [-0.462, 2.772]}
  - {shape: {box: [0.308, 0.616, 0.4]}, pose: [-1.540, 3.234]}
  - {shape: {box: [2.464, 0.308, 0.4]}, pose: [0.462, 3.388]}
  - {shape: {box: [3.388, 0.308, 0.4]}, pose: [0.000, 3.696]}
