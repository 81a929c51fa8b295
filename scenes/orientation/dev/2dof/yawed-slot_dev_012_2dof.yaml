# yawed-slot_dev_012: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.987 rad is 1.553 rad from the start yaw -2.743 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 22: agent_radius=0.140 shape=stick aspect=3 object=0.469x0.156 walls=2 clearance=0.020 gap=0.320 slot=0.216 wall_thickness=0.169 mesh_walls=stl_mm yaw=-2.743 goal_yaw=1.987 yaw_tolerance=0.200
name: yawed-slot_dev_012_2dof
bounds: [-2.749, -1.070, 2.749, 1.070]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.555, -0.734]
object:
  shape: {box: [0.469, 0.156, 0.200]}
  start: [-1.591, -0.031, -2.743]
goal: {center: [2.289, -0.268], size: [0.300, 0.300], yaw: 1.987, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [1.037, 0.100, 0.4]}, pose: [-2.231, 0.530]}
  - {shape: {box: [0.193, 0.100, 0.4]}, pose: [-1.296, 0.530]}
  - {shape: {box: [0.529, 0.100, 0.4]}, pose: [-0.765, 0.530]}
  - {shape: {box: [0.941, 0.100, 0.4]}, pose: [0.289, 0.530]}
  - {shape: {box: [1.091, 0.100, 0.4]}, pose: [1.475, 0.530]}
  - {shape: {box: [0.409, 0.100, 0.4]}, pose: [2.544, 0.530]}
  - {shape: {mesh: {file: meshes/yawed-slot_dev_012_2dof_wall1.stl, scale: 0.001}}, pose: [-1.115, -0.623]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_012_2dof_wall2.stl, scale: 0.001}}, pose: [-1.115, 0.310]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_012_2dof_wall3.stl, scale: 0.001}}, pose: [0.845, -0.487]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_012_2dof_wall4.stl, scale: 0.001}}, pose: [0.845, 0.446]}   # STL in mm
