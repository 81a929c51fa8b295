# yawed-serpentine_test_005: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 270deg, 90 yaw step(s) of 2.5 deg (grid 0.020 m, 938499 nodes expanded)
# needs a turn: the goal yaw -1.950 rad is 1.118 rad from the start yaw -0.832 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000006: agent_radius=0.200 corridor=1.32 cell=0.528 shape=cylinder object=0.296x0.296 corners=3 run=3 yaw=-0.832 goal_yaw=-1.950 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #..#######
#   #..#######
#   ##.#######
#   ##..######
#   ##.......#
#   #######..#
#   ########.#
#   #######..#
#   ##.......#
#   ##..######
#   ##########
name: yawed-serpentine_test_005
bounds: [-2.640, -3.168, 2.640, 3.168]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [-1.320, -2.376]
object:
  shape: {cylinder: [0.148, 0.200]}
  start: [-0.792, -1.848, -0.832]
goal: {center: [-1.320, 2.376], size: [0.317, 0.317], yaw: -1.950, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [5.280, 0.528, 0.4]}, pose: [0.000, -2.904]}
  - {shape: {box: [1.056, 1.056, 0.4]}, pose: [-2.112, -2.112]}
  - {shape: {box: [3.168, 0.528, 0.4]}, pose: [1.056, -2.376]}
  - {shape: {box: [0.528, 2.640, 0.4]}, pose: [2.376, -0.792]}
  - {shape: {box: [3.696, 0.528, 0.4]}, pose: [-0.792, -1.320]}
  - {shape: {box: [4.224, 0.528, 0.4]}, pose: [-0.528, -0.792]}
  - {shape: {box: [3.696, 0.528, 0.4]}, pose: [-0.792, -0.264]}
  - {shape: {box: [1.056, 1.584, 0.4]}, pose: [-2.112, 0.792]}
  - {shape: {box: [3.168, 0.528, 0.4]}, pose: [1.056, 0.792]}
  - {shape: {box: [3.696, 1.584, 0.4]}, pose: [0.792, 1.848]}
  - {shape: {box: [0.528, 1.056, 0.4]}, pose: [-2.376, 2.112]}
  - {shape: {box: [5.280, 0.528, 0.4]}, pose: [0.000, 2.904]}
