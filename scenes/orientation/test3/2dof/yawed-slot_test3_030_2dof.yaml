# yawed-slot_test3_030: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.822 rad is 0.304 rad from the start yaw 3.126 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000048: agent_radius=0.110 shape=stick aspect=5 object=0.546x0.109 walls=4 clearance=0.021 gap=0.262 slot=0.169 wall_thickness=0.246 mesh_walls=stl_mm yaw=3.126 goal_yaw=2.822 yaw_tolerance=0.200
name: yawed-slot_test3_030_2dof
bounds: [-4.482, -0.875, 4.482, 0.875]
robot: robots/disc_agent_r110.urdf
agent_start: [-3.375, -0.572]
object:
  shape: {box: [0.546, 0.109, 0.200]}
  start: [-3.790, -0.243, 3.126]
goal: {center: [3.743, -0.239], size: [0.300, 0.300], yaw: 2.822, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.825, 0.100, 0.4]}, pose: [-4.070, 0.285]}
  - {shape: {box: [0.403, 0.100, 0.4]}, pose: [-3.194, 0.285]}
  - {shape: {box: [0.161, 0.100, 0.4]}, pose: [-2.666, 0.285]}
  - {shape: {box: [1.357, 0.100, 0.4]}, pose: [-1.645, 0.285]}
  - {shape: {box: [1.029, 0.100, 0.4]}, pose: [-0.205, 0.285]}
  - {shape: {box: [0.299, 0.100, 0.4]}, pose: [0.721, 0.285]}
  - {shape: {box: [0.730, 0.100, 0.4]}, pose: [1.481, 0.285]}
  - {shape: {box: [0.468, 0.100, 0.4]}, pose: [2.342, 0.285]}
  - {shape: {box: [0.066, 0.100, 0.4]}, pose: [2.855, 0.285]}
  - {shape: {box: [1.332, 0.100, 0.4]}, pose: [3.816, 0.285]}
  - {shape: {mesh: {file: meshes/yawed-slot_test3_030_2dof_wall1.stl, scale: 0.001}}, pose: [-2.869, -0.580]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_030_2dof_wall2.stl, scale: 0.001}}, pose: [-2.869, 0.109]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_030_2dof_wall3.stl, scale: 0.001}}, pose: [-0.843, -0.717]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_030_2dof_wall4.stl, scale: 0.001}}, pose: [-0.843, -0.028]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_030_2dof_wall5.stl, scale: 0.001}}, pose: [0.993, -0.521]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_030_2dof_wall6.stl, scale: 0.001}}, pose: [0.993, 0.168]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_030_2dof_wall7.stl, scale: 0.001}}, pose: [2.699, -0.487]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_030_2dof_wall8.stl, scale: 0.001}}, pose: [2.699, 0.202]}   # STL in mm
