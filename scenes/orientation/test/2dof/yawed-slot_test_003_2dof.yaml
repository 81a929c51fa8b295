# yawed-slot_test_003: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.169 rad is 1.756 rad from the start yaw 2.925 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000009: agent_radius=0.120 shape=stick aspect=3 object=0.402x0.134 walls=4 clearance=0.030 gap=0.300 slot=0.194 wall_thickness=0.102 mesh_walls=stl_mm yaw=2.925 goal_yaw=1.169 yaw_tolerance=0.200
name: yawed-slot_test_003_2dof
bounds: [-3.709, -1.105, 3.709, 1.105]
robot: robots/disc_agent_r120.urdf
agent_start: [-3.547, -0.593]
object:
  shape: {box: [0.402, 0.134, 0.200]}
  start: [-2.958, -0.416, 2.925]
goal: {center: [3.442, 0.145], size: [0.300, 0.300], yaw: 1.169, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.420, 0.100, 0.4]}, pose: [-3.499, 0.435]}
  - {shape: {box: [0.470, 0.100, 0.4]}, pose: [-2.754, 0.435]}
  - {shape: {box: [1.249, 0.100, 0.4]}, pose: [-1.792, 0.435]}
  - {shape: {box: [0.091, 0.100, 0.4]}, pose: [-0.822, 0.435]}
  - {shape: {box: [0.781, 0.100, 0.4]}, pose: [-0.284, 0.435]}
  - {shape: {box: [0.149, 0.100, 0.4]}, pose: [0.481, 0.435]}
  - {shape: {box: [1.098, 0.100, 0.4]}, pose: [1.206, 0.435]}
  - {shape: {box: [0.072, 0.100, 0.4]}, pose: [2.091, 0.435]}
  - {shape: {box: [0.977, 0.100, 0.4]}, pose: [2.718, 0.435]}
  - {shape: {box: [0.203, 0.100, 0.4]}, pose: [3.607, 0.435]}
  - {shape: {mesh: {file: meshes/yawed-slot_test_003_2dof_wall1.stl, scale: 0.001}}, pose: [-2.468, -0.690]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_003_2dof_wall2.stl, scale: 0.001}}, pose: [-2.468, 0.203]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_003_2dof_wall3.stl, scale: 0.001}}, pose: [-0.726, -0.676]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_003_2dof_wall4.stl, scale: 0.001}}, pose: [-0.726, 0.216]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_003_2dof_wall5.stl, scale: 0.001}}, pose: [0.606, -0.659]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_003_2dof_wall6.stl, scale: 0.001}}, pose: [0.606, 0.232]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_003_2dof_wall7.stl, scale: 0.001}}, pose: [2.178, -0.892]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_003_2dof_wall8.stl, scale: 0.001}}, pose: [2.178, -0.000]}   # STL in mm
