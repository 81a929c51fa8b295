# yawed-serpentine_test3_004: orientation test3 problem of `regrasp scenes --family yawed-serpentine --set test3` (the serpentine family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.832 rad is 1.782 rad from the start yaw -2.614 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3000008: agent_radius=0.200 corridor=1.23 cell=0.492 shape=ell object=0.285x0.285 corners=3 run=11 yaw=-2.614 goal_yaw=-0.832 yaw_tolerance=0.200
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
#   ##################
name: yawed-serpentine_test3_004_2dof
bounds: [-4.428, -2.952, 4.428, 2.952]
robot: robots/disc_agent_r200.urdf
agent_start: [-3.198, -1.722]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.475}}
  start: [-2.706, -1.722, -2.614]
goal: {center: [-3.198, 2.214], size: [0.295, 0.295], yaw: -0.832, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [8.856, 0.492, 0.4]}, pose: [0.000, -2.706]}
  - {shape: {box: [0.984, 0.984, 0.4]}, pose: [-3.936, -1.968]}
  - {shape: {box: [6.888, 0.492, 0.4]}, pose: [0.984, -2.214]}
  - {shape: {box: [0.492, 2.460, 0.4]}, pose: [4.182, -0.738]}
  - {shape: {box: [7.380, 0.492, 0.4]}, pose: [-0.738, -1.230]}
  - {shape: {box: [7.872, 0.492, 0.4]}, pose: [-0.492, -0.738]}
  - {shape: {box: [7.380, 0.492, 0.4]}, pose: [-0.738, -0.246]}
  - {shape: {box: [0.984, 1.476, 0.4]}, pose: [-3.936, 0.738]}
  - {shape: {box: [6.888, 0.492, 0.4]}, pose: [0.984, 0.738]}
  - {shape: {box: [7.380, 1.476, 0.4]}, pose: [0.738, 1.722]}
  - {shape: {box: [0.492, 0.984, 0.4]}, pose: [-4.182, 1.968]}
  - {shape: {box: [8.856, 0.492, 0.4]}, pose: [0.000, 2.706]}
