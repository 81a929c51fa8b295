# yawed-slot_dev_024: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.376 rad is 1.854 rad from the start yaw -2.053 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 46: agent_radius=0.110 shape=stick aspect=3 object=0.360x0.120 walls=3 clearance=0.045 gap=0.310 slot=0.180 wall_thickness=0.060 mesh_walls=stl_mm yaw=-2.053 goal_yaw=2.376 yaw_tolerance=0.200
name: yawed-slot_dev_024_2dof
bounds: [-2.625, -0.760, 2.625, 0.760]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.790, -0.060]
object:
  shape: {box: [0.360, 0.120, 0.200]}
  start: [-2.068, -0.263, -2.053]
goal: {center: [2.074, -0.133], size: [0.300, 0.300], yaw: 2.376, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.615, 0.100, 0.4]}, pose: [-2.317, 0.270]}
  - {shape: {box: [0.425, 0.100, 0.4]}, pose: [-1.487, 0.270]}
  - {shape: {box: [0.151, 0.100, 0.4]}, pose: [-1.139, 0.270]}
  - {shape: {box: [0.709, 0.100, 0.4]}, pose: [-0.399, 0.270]}
  - {shape: {box: [0.701, 0.100, 0.4]}, pose: [0.365, 0.270]}
  - {shape: {box: [0.429, 0.100, 0.4]}, pose: [1.240, 0.270]}
  - {shape: {box: [0.747, 0.100, 0.4]}, pose: [1.888, 0.270]}
  - {shape: {box: [0.053, 0.100, 0.4]}, pose: [2.598, 0.270]}
  - {shape: {mesh: {file: meshes/yawed-slot_dev_024_2dof_wall1.stl, scale: 0.001}}, pose: [-1.245, -0.565]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_024_2dof_wall2.stl, scale: 0.001}}, pose: [-1.245, 0.066]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_024_2dof_wall3.stl, scale: 0.001}}, pose: [-0.015, -0.593]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_024_2dof_wall4.stl, scale: 0.001}}, pose: [-0.015, 0.037]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_024_2dof_wall5.stl, scale: 0.001}}, pose: [1.485, -0.495]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_024_2dof_wall6.stl, scale: 0.001}}, pose: [1.485, 0.135]}   # STL in mm
