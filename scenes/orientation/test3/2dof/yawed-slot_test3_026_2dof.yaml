# yawed-slot_test3_026: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -3.001 rad is 0.502 rad from the start yaw 2.780 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000040: agent_radius=0.250 shape=stick aspect=5 object=0.755x0.151 walls=4 clearance=0.041 gap=0.582 slot=0.211 wall_thickness=0.455 mesh_walls=stl_mm yaw=2.780 goal_yaw=-3.001 yaw_tolerance=0.200
name: yawed-slot_test3_026_2dof
bounds: [-6.765, -1.520, 6.765, 1.520]
robot: robots/disc_agent_r250.urdf
agent_start: [-5.070, -0.880]
object:
  shape: {box: [0.755, 0.151, 0.200]}
  start: [-5.194, -1.284, 2.780]
goal: {center: [5.913, -1.125], size: [0.300, 0.300], yaw: -3.001, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.637, 0.100, 0.4]}, pose: [-6.447, 0.680]}
  - {shape: {box: [0.851, 0.100, 0.4]}, pose: [-5.121, 0.680]}
  - {shape: {box: [1.656, 0.100, 0.4]}, pose: [-3.412, 0.680]}
  - {shape: {box: [0.182, 0.100, 0.4]}, pose: [-1.911, 0.680]}
  - {shape: {box: [1.603, 0.100, 0.4]}, pose: [-0.564, 0.680]}
  - {shape: {box: [0.155, 0.100, 0.4]}, pose: [0.897, 0.680]}
  - {shape: {box: [0.738, 0.100, 0.4]}, pose: [1.799, 0.680]}
  - {shape: {box: [1.190, 0.100, 0.4]}, pose: [3.345, 0.680]}
  - {shape: {box: [1.049, 0.100, 0.4]}, pose: [4.919, 0.680]}
  - {shape: {box: [0.739, 0.100, 0.4]}, pose: [6.396, 0.680]}
  - {shape: {mesh: {file: meshes/yawed-slot_test3_026_2dof_wall1.stl, scale: 0.001}}, pose: [-4.468, -1.045]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_026_2dof_wall2.stl, scale: 0.001}}, pose: [-4.468, 0.185]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_026_2dof_wall3.stl, scale: 0.001}}, pose: [-1.593, -0.886]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_026_2dof_wall4.stl, scale: 0.001}}, pose: [-1.593, 0.345]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_026_2dof_wall5.stl, scale: 0.001}}, pose: [1.202, -0.781]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_026_2dof_wall6.stl, scale: 0.001}}, pose: [1.202, 0.449]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_026_2dof_wall7.stl, scale: 0.001}}, pose: [4.168, -0.993]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_026_2dof_wall8.stl, scale: 0.001}}, pose: [4.168, 0.237]}   # STL in mm
