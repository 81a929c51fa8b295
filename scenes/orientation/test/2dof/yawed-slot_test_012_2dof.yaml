# yawed-slot_test_012: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.032 rad is 1.481 rad from the start yaw 0.551 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000028: agent_radius=0.130 shape=stick aspect=3 object=0.458x0.153 walls=4 clearance=0.029 gap=0.318 slot=0.213 wall_thickness=0.158 mesh_walls=stl_mm yaw=0.551 goal_yaw=2.032 yaw_tolerance=0.200
name: yawed-slot_test_012_2dof
bounds: [-4.226, -0.920, 4.226, 0.920]
robot: robots/disc_agent_r130.urdf
agent_start: [-3.395, -0.077]
object:
  shape: {box: [0.458, 0.153, 0.200]}
  start: [-3.571, -0.724, 0.551]
goal: {center: [3.872, -0.709], size: [0.300, 0.300], yaw: 2.032, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.532, 0.100, 0.4]}, pose: [-3.960, 0.220]}
  - {shape: {box: [0.670, 0.100, 0.4]}, pose: [-3.041, 0.220]}
  - {shape: {box: [1.136, 0.100, 0.4]}, pose: [-1.980, 0.220]}
  - {shape: {box: [0.076, 0.100, 0.4]}, pose: [-1.056, 0.220]}
  - {shape: {box: [0.898, 0.100, 0.4]}, pose: [-0.411, 0.220]}
  - {shape: {box: [0.434, 0.100, 0.4]}, pose: [0.573, 0.220]}
  - {shape: {box: [0.667, 0.100, 0.4]}, pose: [1.282, 0.220]}
  - {shape: {box: [0.565, 0.100, 0.4]}, pose: [2.215, 0.220]}
  - {shape: {box: [0.905, 0.100, 0.4]}, pose: [3.109, 0.220]}
  - {shape: {box: [0.347, 0.100, 0.4]}, pose: [4.053, 0.220]}
  - {shape: {mesh: {file: meshes/yawed-slot_test_012_2dof_wall1.stl, scale: 0.001}}, pose: [-2.627, -0.672]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_012_2dof_wall2.stl, scale: 0.001}}, pose: [-2.627, 0.029]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_012_2dof_wall3.stl, scale: 0.001}}, pose: [-0.939, -0.762]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_012_2dof_wall4.stl, scale: 0.001}}, pose: [-0.939, -0.061]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_012_2dof_wall5.stl, scale: 0.001}}, pose: [0.869, -0.674]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_012_2dof_wall6.stl, scale: 0.001}}, pose: [0.869, 0.027]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_012_2dof_wall7.stl, scale: 0.001}}, pose: [2.577, -0.725]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_012_2dof_wall8.stl, scale: 0.001}}, pose: [2.577, -0.024]}   # STL in mm
