# yawed-slot_dev_017: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 127 yaw step(s) of 2.5 deg (grid 0.020 m, 4150888 nodes expanded)
# needs a turn: the goal yaw -0.055 rad is 2.825 rad from the start yaw -2.880 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 33: agent_radius=0.240 shape=stick aspect=3 object=0.706x0.235 walls=4 clearance=0.041 gap=0.562 slot=0.295 wall_thickness=0.406 mesh_walls=stl_mm yaw=-2.880 goal_yaw=-0.055 yaw_tolerance=0.200
name: yawed-slot_dev_017
bounds: [-6.477, -1.485, 6.477, 1.485]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-4.625, -1.030]
object:
  shape: {box: [0.706, 0.235, 0.200]}
  start: [-4.615, -0.256, -2.880]
goal: {center: [5.756, -0.683], size: [0.300, 0.300], yaw: -0.055, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.311, 0.100, 0.4]}, pose: [-6.321, 0.665]}
  - {shape: {box: [1.467, 0.100, 0.4]}, pose: [-4.870, 0.665]}
  - {shape: {box: [1.589, 0.100, 0.4]}, pose: [-2.936, 0.665]}
  - {shape: {box: [0.059, 0.100, 0.4]}, pose: [-1.550, 0.665]}
  - {shape: {box: [1.250, 0.100, 0.4]}, pose: [-0.490, 0.665]}
  - {shape: {box: [0.318, 0.100, 0.4]}, pose: [0.856, 0.665]}
  - {shape: {box: [1.313, 0.100, 0.4]}, pose: [2.077, 0.665]}
  - {shape: {box: [0.545, 0.100, 0.4]}, pose: [3.568, 0.665]}
  - {shape: {box: [1.603, 0.100, 0.4]}, pose: [5.048, 0.665]}
  - {shape: {box: [0.065, 0.100, 0.4]}, pose: [6.444, 0.665]}
  - {shape: {mesh: {file: meshes/yawed-slot_dev_017_wall1.stl, scale: 0.001}}, pose: [-3.934, -1.162]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_017_wall2.stl, scale: 0.001}}, pose: [-3.934, 0.086]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_017_wall3.stl, scale: 0.001}}, pose: [-1.318, -0.803]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_017_wall4.stl, scale: 0.001}}, pose: [-1.318, 0.444]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_017_wall5.stl, scale: 0.001}}, pose: [1.218, -1.314]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_017_wall6.stl, scale: 0.001}}, pose: [1.218, -0.067]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_017_wall7.stl, scale: 0.001}}, pose: [4.044, -0.856]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_017_wall8.stl, scale: 0.001}}, pose: [4.044, 0.391]}   # STL in mm
