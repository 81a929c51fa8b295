# yawed-serpentine_test3_013: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part2 side+x +0.25, 33 yaw step(s) of 2.5 deg (grid 0.020 m, 3006122 nodes expanded)
# needs a turn: the goal yaw 1.663 rad is 1.631 rad from the start yaw -2.989 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000018: agent_radius=0.230 corridor=1.40 cell=0.644 shape=ell object=0.406x0.406 corners=12 run=6 yaw=-2.989 goal_yaw=1.663 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ############
#   #########..#
#   #..........#
#   #..#########
#   #.##########
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   #.##########
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   #.##########
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   ############
name: yawed-serpentine_test3_013
bounds: [-3.864, -9.338, 3.864, 9.338]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [-2.898, -7.728]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.676667}}
  start: [-2.254, -7.728, -2.989]
goal: {center: [2.898, 7.728], size: [0.386, 0.386], yaw: 1.663, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.728, 0.644, 0.4]}, pose: [0.000, -9.016]}
  - {shape: {box: [0.644, 1.288, 0.4]}, pose: [-3.542, -8.050]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [0.966, -8.372]}
  - {shape: {box: [0.644, 3.220, 0.4]}, pose: [3.542, -6.440]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [-0.966, -7.084]}
  - {shape: {box: [6.440, 0.644, 0.4]}, pose: [-0.644, -6.440]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [-0.966, -5.796]}
  - {shape: {box: [0.644, 3.220, 0.4]}, pose: [-3.542, -3.864]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [0.966, -4.508]}
  - {shape: {box: [6.440, 0.644, 0.4]}, pose: [0.644, -3.864]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [0.966, -3.220]}
  - {shape: {box: [0.644, 3.220, 0.4]}, pose: [3.542, -1.288]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [-0.966, -1.932]}
  - {shape: {box: [6.440, 0.644, 0.4]}, pose: [-0.644, -1.288]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [-0.966, -0.644]}
  - {shape: {box: [0.644, 3.220, 0.4]}, pose: [-3.542, 1.288]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [0.966, 0.644]}
  - {shape: {box: [6.440, 0.644, 0.4]}, pose: [0.644, 1.288]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [0.966, 1.932]}
  - {shape: {box: [0.644, 3.220, 0.4]}, pose: [3.542, 3.864]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [-0.966, 3.220]}
  - {shape: {box: [6.440, 0.644, 0.4]}, pose: [-0.644, 3.864]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [-0.966, 4.508]}
  - {shape: {box: [0.644, 3.220, 0.4]}, pose: [-3.542, 6.440]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [0.966, 5.796]}
  - {shape: {box: [6.440, 0.644, 0.4]}, pose: [0.644, 6.440]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [0.966, 7.084]}
  - {shape: {box: [0.644, 1.288, 0.4]}, pose: [3.542, 8.050]}
  - {shape: {box: [5.796, 0.644, 0.4]}, pose: [-0.966, 8.372]}
  - {shape: {box: [7.728, 0.644, 0.4]}, pose: [0.000, 9.016]}
