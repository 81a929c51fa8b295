# yawed-slot_test3_012: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x -0.25, 98 yaw step(s) of 2.5 deg (grid 0.020 m, 5990881 nodes expanded)
# needs a turn: the goal yaw -0.864 rad is 2.456 rad from the start yaw 2.963 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000021: agent_radius=0.170 shape=stick aspect=4 object=0.613x0.153 walls=3 clearance=0.015 gap=0.370 slot=0.213 wall_thickness=0.313 mesh_walls=stl_mm yaw=2.963 goal_yaw=-0.864 yaw_tolerance=0.200
name: yawed-slot_test3_012
bounds: [-4.114, -1.145, 4.114, 1.145]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-3.063, -0.951]
object:
  shape: {box: [0.613, 0.153, 0.200]}
  start: [-2.813, -0.128, 2.963]
goal: {center: [2.810, -0.614], size: [0.300, 0.300], yaw: -0.864, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [1.456, 0.100, 0.4]}, pose: [-3.386, 0.365]}
  - {shape: {box: [0.204, 0.100, 0.4]}, pose: [-2.186, 0.365]}
  - {shape: {box: [1.237, 0.100, 0.4]}, pose: [-1.153, 0.365]}
  - {shape: {box: [0.063, 0.100, 0.4]}, pose: [-0.133, 0.365]}
  - {shape: {box: [0.510, 0.100, 0.4]}, pose: [0.466, 0.365]}
  - {shape: {box: [0.950, 0.100, 0.4]}, pose: [1.567, 0.365]}
  - {shape: {box: [1.303, 0.100, 0.4]}, pose: [3.006, 0.365]}
  - {shape: {box: [0.087, 0.100, 0.4]}, pose: [4.071, 0.365]}
  - {shape: {mesh: {file: meshes/yawed-slot_test3_012_wall1.stl, scale: 0.001}}, pose: [-1.928, -0.821]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_012_wall2.stl, scale: 0.001}}, pose: [-1.928, 0.066]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_012_wall3.stl, scale: 0.001}}, pose: [0.055, -0.789]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_012_wall4.stl, scale: 0.001}}, pose: [0.055, 0.097]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_012_wall5.stl, scale: 0.001}}, pose: [2.198, -0.851]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_012_wall6.stl, scale: 0.001}}, pose: [2.198, 0.036]}   # STL in mm
