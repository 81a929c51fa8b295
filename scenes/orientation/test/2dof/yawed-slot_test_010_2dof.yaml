# yawed-slot_test_010: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.297 rad is 2.256 rad from the start yaw 1.730 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000026: agent_radius=0.180 shape=stick aspect=5 object=0.673x0.135 walls=2 clearance=0.020 gap=0.400 slot=0.195 wall_thickness=0.373 mesh_walls=stl_mm yaw=1.730 goal_yaw=-2.297 yaw_tolerance=0.200
name: yawed-slot_test_010_2dof
bounds: [-3.313, -1.095, 3.313, 1.095]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.617, -0.519]
object:
  shape: {box: [0.673, 0.135, 0.200]}
  start: [-2.065, -0.205, 1.730]
goal: {center: [1.836, -0.127], size: [0.300, 0.300], yaw: -2.297, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.598, 0.100, 0.4]}, pose: [-3.014, 0.355]}
  - {shape: {box: [1.002, 0.100, 0.4]}, pose: [-1.814, 0.355]}
  - {shape: {box: [0.189, 0.100, 0.4]}, pose: [-0.845, 0.355]}
  - {shape: {box: [1.341, 0.100, 0.4]}, pose: [0.319, 0.355]}
  - {shape: {box: [0.908, 0.100, 0.4]}, pose: [1.817, 0.355]}
  - {shape: {box: [0.642, 0.100, 0.4]}, pose: [2.992, 0.355]}
  - {shape: {mesh: {file: meshes/yawed-slot_test_010_2dof_wall1.stl, scale: 0.001}}, pose: [-1.127, -0.769]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_010_2dof_wall2.stl, scale: 0.001}}, pose: [-1.127, 0.078]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_010_2dof_wall3.stl, scale: 0.001}}, pose: [1.176, -0.787]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test_010_2dof_wall4.stl, scale: 0.001}}, pose: [1.176, 0.060]}   # STL in mm
