# yawed-serpentine_test_006: orientation test problem of `regrasp scenes --family yawed-serpentine --set test` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part2 side-x +0.00, 100 yaw step(s) of 2.5 deg (grid 0.020 m, 877730 nodes expanded)
# needs a turn: the goal yaw -1.789 rad is 3.070 rad from the start yaw 1.424 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 1000007: agent_radius=0.190 corridor=1.20 cell=0.456 shape=ell object=0.192x0.192 corners=4 run=4 yaw=1.424 goal_yaw=-1.789 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ##########
#   #######..#
#   #........#
#   #..#######
#   #.########
#   #..#######
#   #........#
#   #######..#
#   ########.#
#   #######..#
#   #........#
#   #..#######
#   ##########
name: yawed-serpentine_test_006
bounds: [-2.280, -2.964, 2.280, 2.964]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-1.140, -2.280]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.32}}
  start: [-1.140, -1.824, 1.424]
goal: {center: [1.596, 1.824], size: [0.274, 0.274], yaw: -1.789, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [4.560, 0.456, 0.4]}, pose: [0.000, -2.736]}
  - {shape: {box: [0.456, 0.912, 0.4]}, pose: [-2.052, -2.052]}
  - {shape: {box: [3.192, 0.456, 0.4]}, pose: [0.684, -2.280]}
  - {shape: {box: [0.456, 2.280, 0.4]}, pose: [2.052, -0.912]}
  - {shape: {box: [3.192, 0.456, 0.4]}, pose: [-0.684, -1.368]}
  - {shape: {box: [3.648, 0.456, 0.4]}, pose: [-0.456, -0.912]}
  - {shape: {box: [3.192, 0.456, 0.4]}, pose: [-0.684, -0.456]}
  - {shape: {box: [0.456, 2.280, 0.4]}, pose: [-2.052, 0.912]}
  - {shape: {box: [3.192, 0.456, 0.4]}, pose: [0.684, 0.456]}
  - {shape: {box: [3.648, 0.456, 0.4]}, pose: [0.456, 0.912]}
  - {shape: {box: [3.192, 0.456, 0.4]}, pose: [0.684, 1.368]}
  - {shape: {box: [0.456, 0.912, 0.4]}, pose: [2.052, 2.052]}
  - {shape: {box: [3.192, 0.456, 0.4]}, pose: [-0.684, 2.280]}
  - {shape: {box: [4.560, 0.456, 0.4]}, pose: [0.000, 2.736]}
