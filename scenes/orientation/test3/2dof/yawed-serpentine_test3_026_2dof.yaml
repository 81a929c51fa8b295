# yawed-serpentine_test3_026: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.116 rad is 2.226 rad from the start yaw -2.941 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000034: agent_radius=0.200 corridor=1.19 cell=0.476 shape=stick aspect=3 object=0.305x0.102 corners=11 run=11 yaw=-2.941 goal_yaw=1.116 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##################
#   #..###############
#   #..###############
#   ##.###############
#   ##..##############
#   ##...............#
#   ###############..#
#   ################.#
#   ###############..#
#   ##...............#
#   ##..##############
#   ##.###############
#   ##..##############
#   ##...............#
#   ###############..#
#   ################.#
#   ###############..#
#   ##...............#
#   ##..##############
#   ##.###############
#   ##..##############
#   ##...............#
#   ###############..#
#   ################.#
#   ###############..#
#   ##...............#
#   ##..##############
#   ##################
name: yawed-serpentine_test3_026_2dof
bounds: [-4.284, -6.664, 4.284, 6.664]
robot: robots/disc_agent_r200.urdf
agent_start: [-3.094, -5.474]
object:
  shape: {box: [0.305, 0.102, 0.200]}
  start: [-2.618, -5.474, -2.941]
goal: {center: [-3.094, 5.950], size: [0.286, 0.286], yaw: 1.116, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.568, 0.476, 0.4]}, pose: [0.000, -6.426]}
  - {shape: {box: [0.952, 0.952, 0.4]}, pose: [-3.808, -5.712]}
  - {shape: {box: [6.664, 0.476, 0.4]}, pose: [0.952, -5.950]}
  - {shape: {box: [0.476, 2.380, 0.4]}, pose: [4.046, -4.522]}
  - {shape: {box: [7.140, 0.476, 0.4]}, pose: [-0.714, -4.998]}
  - {shape: {box: [7.616, 0.476, 0.4]}, pose: [-0.476, -4.522]}
  - {shape: {box: [7.140, 0.476, 0.4]}, pose: [-0.714, -4.046]}
  - {shape: {box: [0.952, 2.380, 0.4]}, pose: [-3.808, -2.618]}
  - {shape: {box: [6.664, 0.476, 0.4]}, pose: [0.952, -3.094]}
  - {shape: {box: [7.140, 0.476, 0.4]}, pose: [0.714, -2.618]}
  - {shape: {box: [6.664, 0.476, 0.4]}, pose: [0.952, -2.142]}
  - {shape: {box: [0.476, 2.380, 0.4]}, pose: [4.046, -0.714]}
  - {shape: {box: [7.140, 0.476, 0.4]}, pose: [-0.714, -1.190]}
  - {shape: {box: [7.616, 0.476, 0.4]}, pose: [-0.476, -0.714]}
  - {shape: {box: [7.140, 0.476, 0.4]}, pose: [-0.714, -0.238]}
  - {shape: {box: [0.952, 2.380, 0.4]}, pose: [-3.808, 1.190]}
  - {shape: {box: [6.664, 0.476, 0.4]}, pose: [0.952, 0.714]}
  - {shape: {box: [7.140, 0.476, 0.4]}, pose: [0.714, 1.190]}
  - {shape: {box: [6.664, 0.476, 0.4]}, pose: [0.952, 1.666]}
  - {shape: {box: [0.476, 2.380, 0.4]}, pose: [4.046, 3.094]}
  - {shape: {box: [7.140, 0.476, 0.4]}, pose: [-0.714, 2.618]}
  - {shape: {box: [7.616, 0.476, 0.4]}, pose: [-0.476, 3.094]}
  - {shape: {box: [7.140, 0.476, 0.4]}, pose: [-0.714, 3.570]}
  - {shape: {box: [0.952, 1.428, 0.4]}, pose: [-3.808, 4.522]}
  - {shape: {box: [6.664, 0.476, 0.4]}, pose: [0.952, 4.522]}
  - {shape: {box: [7.140, 1.428, 0.4]}, pose: [0.714, 5.474]}
  - {shape: {box: [0.476, 0.952, 0.4]}, pose: [-4.046, 5.712]}
  - {shape: {box: [8.568, 0.476, 0.4]}, pose: [0.000, 6.426]}
