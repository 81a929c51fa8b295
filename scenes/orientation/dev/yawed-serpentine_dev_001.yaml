# yawed-serpentine_dev_001: orientation dev problem of `regrasp scenes --family yawed-serpentine --set dev` (the serpentine family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-y -0.25, 146 yaw step(s) of 2.5 deg (grid 0.020 m, 2216460 nodes expanded)
# needs a turn: the goal yaw 2.521 rad is 2.493 rad from the start yaw -1.269 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-serpentine seed 3: agent_radius=0.150 corridor=1.46 cell=0.438 shape=ell object=0.298x0.298 corners=5 run=9 yaw=-1.269 goal_yaw=2.521 yaw_tolerance=0.200
# Layout ('#' wall cell, '.' free):
#   ################
#   #############..#
#   #############..#
#   #############.##
#   ############..##
#   #.............##
#   #..#############
#   #.##############
#   #..#############
#   #.............##
#   ############..##
#   #############.##
#   ############..##
#   #.............##
#   #..#############
#   ################
name: yawed-serpentine_dev_001
bounds: [-3.504, -3.504, 3.504, 3.504]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-2.847, -2.409]
object:
  shape: {mesh: {file: meshes/ell.obj, scale: 0.496667}}
  start: [-2.409, -2.409, -1.269]
goal: {center: [2.409, 2.847], size: [0.263, 0.263], yaw: 2.521, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [7.008, 0.438, 0.4]}, pose: [0.000, -3.285]}
  - {shape: {box: [0.438, 0.876, 0.4]}, pose: [-3.285, -2.628]}
  - {shape: {box: [5.694, 0.438, 0.4]}, pose: [0.657, -2.847]}
  - {shape: {box: [0.876, 2.190, 0.4]}, pose: [3.066, -1.533]}
  - {shape: {box: [5.256, 0.438, 0.4]}, pose: [-0.876, -1.971]}
  - {shape: {box: [5.694, 0.438, 0.4]}, pose: [-0.657, -1.533]}
  - {shape: {box: [5.256, 0.438, 0.4]}, pose: [-0.876, -1.095]}
  - {shape: {box: [0.438, 2.190, 0.4]}, pose: [-3.285, 0.219]}
  - {shape: {box: [5.694, 0.438, 0.4]}, pose: [0.657, -0.219]}
  - {shape: {box: [6.132, 0.438, 0.4]}, pose: [0.438, 0.219]}
  - {shape: {box: [5.694, 0.438, 0.4]}, pose: [0.657, 0.657]}
  - {shape: {box: [0.876, 1.314, 0.4]}, pose: [3.066, 1.533]}
  - {shape: {box: [5.256, 0.438, 0.4]}, pose: [-0.876, 1.533]}
  - {shape: {box: [5.694, 1.314, 0.4]}, pose: [-0.657, 2.409]}
  - {shape: {box: [0.438, 0.876, 0.4]}, pose: [3.285, 2.628]}
  - {shape: {box: [7.008, 0.438, 0.4]}, pose: [0.000, 3.285]}
