# yawed-slot_test2_015: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.459 rad is 2.761 rad from the start yaw -3.063 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000029: agent_radius=0.100 shape=stick aspect=4 object=0.368x0.092 walls=4 clearance=0.037 gap=0.274 slot=0.152 wall_thickness=0.068 mesh_walls=stl_mm yaw=-3.063 goal_yaw=0.459 yaw_tolerance=0.200
name: yawed-slot_test2_015_2dof
bounds: [-3.386, -0.975, 3.386, 0.975]
robot: robots/disc_agent_r100.urdf
agent_start: [-2.839, -0.604]
object:
  shape: {box: [0.368, 0.092, 0.200]}
  start: [-2.710, 0.188, -3.063]
goal: {center: [2.810, -0.380], size: [0.300, 0.300], yaw: 0.459, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.106, 0.100, 0.4]}, pose: [-3.333, 0.345]}
  - {shape: {box: [0.810, 0.100, 0.4]}, pose: [-2.601, 0.345]}
  - {shape: {box: [0.368, 0.100, 0.4]}, pose: [-1.944, 0.345]}
  - {shape: {box: [0.528, 0.100, 0.4]}, pose: [-1.222, 0.345]}
  - {shape: {box: [0.520, 0.100, 0.4]}, pose: [-0.630, 0.345]}
  - {shape: {box: [0.596, 0.100, 0.4]}, pose: [0.202, 0.345]}
  - {shape: {box: [0.234, 0.100, 0.4]}, pose: [0.685, 0.345]}
  - {shape: {box: [1.002, 0.100, 0.4]}, pose: [1.577, 0.345]}
  - {shape: {box: [0.445, 0.100, 0.4]}, pose: [2.369, 0.345]}
  - {shape: {box: [0.521, 0.100, 0.4]}, pose: [3.125, 0.345]}
  - {shape: {mesh: {file: meshes/yawed-slot_test2_015_2dof_wall1.stl, scale: 0.001}}, pose: [-2.162, -0.893]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_015_2dof_wall2.stl, scale: 0.001}}, pose: [-2.162, -0.132]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_015_2dof_wall3.stl, scale: 0.001}}, pose: [-0.924, -0.670]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_015_2dof_wall4.stl, scale: 0.001}}, pose: [-0.924, 0.091]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_015_2dof_wall5.stl, scale: 0.001}}, pose: [0.534, -0.856]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_015_2dof_wall6.stl, scale: 0.001}}, pose: [0.534, -0.095]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_015_2dof_wall7.stl, scale: 0.001}}, pose: [2.112, -0.719]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_015_2dof_wall8.stl, scale: 0.001}}, pose: [2.112, 0.042]}   # STL in mm
