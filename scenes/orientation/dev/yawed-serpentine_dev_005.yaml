# yawed-serpentine_dev_005: orientation dev problem of `regrasp scenes --family yawed-serpentine --set dev` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y +0.00, 196 yaw step(s) of 2.5 deg (grid 0.020 m, 766941 nodes expanded)
# needs a turn: the goal yaw -2.762 rad is 2.466 rad from the start yaw -0.296 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 9: agent_radius=0.200 corridor=1.18 cell=0.472 shape=box object=0.189x0.189 corners=8 run=9 yaw=-0.296 goal_yaw=-2.762 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ###############
#   ############..#
#   #.............#
#   #..############
#   #.#############
#   #..############
#   #.............#
#   ############..#
#   #############.#
#   ############..#
#   #.............#
#   #..############
#   #.#############
#   #..############
#   #.............#
#   ############..#
#   #############.#
#   ############..#
#   #.............#
#   #..############
#   ###############
name: yawed-serpentine_dev_005
bounds: [-3.540, -4.956, 3.540, 4.956]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-2.832, -4.248]
object:
  shape: {box: [0.189, 0.189, 0.200]}
  start: [-2.360, -3.776, -0.296]
goal: {center: [2.832, 3.776], size: [0.283, 0.283], yaw: -2.762, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.080, 0.472, 0.4]}, pose: [0.000, -4.720]}
  - {shape: {box: [0.472, 0.944, 0.4]}, pose: [-3.304, -4.012]}
  - {shape: {box: [5.664, 0.472, 0.4]}, pose: [0.708, -4.248]}
  - {shape: {box: [0.472, 2.360, 0.4]}, pose: [3.304, -2.832]}
  - {shape: {box: [5.664, 0.472, 0.4]}, pose: [-0.708, -3.304]}
  - {shape: {box: [6.136, 0.472, 0.4]}, pose: [-0.472, -2.832]}
  - {shape: {box: [5.664, 0.472, 0.4]}, pose: [-0.708, -2.360]}
  - {shape: {box: [0.472, 2.360, 0.4]}, pose: [-3.304, -0.944]}
  - {shape: {box: [5.664, 0.472, 0.4]}, pose: [0.708, -1.416]}
  - {shape: {box: [6.136, 0.472, 0.4]}, pose: [0.472, -0.944]}
  - {shape: {box: [5.664, 0.472, 0.4]}, pose: [0.708, -0.472]}
  - {shape: {box: [0.472, 2.360, 0.4]}, pose: [3.304, 0.944]}
  - {shape: {box: [5.664, 0.472, 0.4]}, pose: [-0.708, 0.472]}
  - {shape: {box: [6.136, 0.472, 0.4]}, pose: [-0.472, 0.944]}
  - {shape: {box: [5.664, 0.472, 0.4]}, pose: [-0.708, 1.416]}
  - {shape: {box: [0.472, 2.360, 0.4]}, pose: [-3.304, 2.832]}
  - {shape: {box: [5.664, 0.472, 0.4]}, pose: [0.708, 2.360]}
  - {shape: {box: [6.136, 0.472, 0.4]}, pose: [0.472, 2.832]}
  - {shape: {box: [5.664, 0.472, 0.4]}, pose: [0.708, 3.304]}
  - {shape: {box: [0.472, 0.944, 0.4]}, pose: [3.304, 4.012]}
  - {shape: {box: [5.664, 0.472, 0.4]}, pose: [-0.708, 4.248]}
  - {shape: {box: [7.080, 0.472, 0.4]}, pose: [0.000, 4.720]}
