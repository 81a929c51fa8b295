# yawed-slot_test_013: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.545 rad is 2.957 rad from the start yaw -0.781 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000029: agent_radius=0.250 shape=stick aspect=3 object=0.677x0.226 walls=3 clearance=0.023 gap=0.546 slot=0.286 wall_thickness=0.377 mesh_walls=stl_mm yaw=-0.781 goal_yaw=2.545 yaw_tolerance=0.200
name: yawed-slot_test_013_2dof
bounds: [-5.055, -1.400, 5.055, 1.400]
robot: robots/disc_agent_r250.urdf
agent_start: [-3.369, -0.202]
object:
  shape: {box: [0.677, 0.226, 0.200]}
  start: [-4.105, -0.145, -0.781]
goal: {center: [4.231, -1.187], size: [0.300, 0.300], yaw: 2.545, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.337, 0.100, 0.4]}, pose: [-4.887, 0.500]}
  - {shape: {box: [1.187, 0.100, 0.4]}, pose: [-3.579, 0.500]}
  - {shape: {box: [1.451, 0.100, 0.4]}, pose: [-1.883, 0.500]}
  - {shape: {box: [0.313, 0.100, 0.4]}, pose: [-0.455, 0.500]}
  - {shape: {box: [0.575, 0.100, 0.4]}, pose: [0.366, 0.500]}
  - {shape: {box: [1.189, 0.100, 0.4]}, pose: [1.794, 0.500]}
  - {shape: {box: [1.620, 0.100, 0.4]}, pose: [3.576, 0.500]}
  - {shape: {box: [0.124, 0.100, 0.4]}, pose: [4.994, 0.500]}
  - {shape: {mesh: {file: meshes/yawed-slot_test_013_2dof_wall1.stl, scale: 0.001}}, pose: [-2.797, -0.744]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_013_2dof_wall2.stl, scale: 0.001}}, pose: [-2.797, 0.375]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_013_2dof_wall3.stl, scale: 0.001}}, pose: [-0.110, -0.871]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_013_2dof_wall4.stl, scale: 0.001}}, pose: [-0.110, 0.247]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_013_2dof_wall5.stl, scale: 0.001}}, pose: [2.577, -0.838]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_013_2dof_wall6.stl, scale: 0.001}}, pose: [2.577, 0.280]}   # STL in mm
