# yawed-slot_test3_024: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.251 rad is 3.010 rad from the start yaw 3.022 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000038: agent_radius=0.200 shape=stick aspect=4 object=0.617x0.154 walls=2 clearance=0.045 gap=0.490 slot=0.214 wall_thickness=0.317 mesh_walls=stl_mm yaw=3.022 goal_yaw=-0.251 yaw_tolerance=0.200
name: yawed-slot_test3_024_2dof
bounds: [-3.327, -1.360, 3.327, 1.360]
robot: robots/disc_agent_r200.urdf
agent_start: [-2.278, -0.010]
object:
  shape: {box: [0.617, 0.154, 0.200]}
  start: [-1.960, -1.158, 3.022]
goal: {center: [2.166, 0.149], size: [0.300, 0.300], yaw: -0.251, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [1.392, 0.100, 0.4]}, pose: [-2.631, 0.430]}
  - {shape: {box: [0.168, 0.100, 0.4]}, pose: [-1.361, 0.430]}
  - {shape: {box: [0.898, 0.100, 0.4]}, pose: [-0.511, 0.430]}
  - {shape: {box: [0.542, 0.100, 0.4]}, pose: [0.699, 0.430]}
  - {shape: {box: [1.238, 0.100, 0.4]}, pose: [1.906, 0.430]}
  - {shape: {box: [0.312, 0.100, 0.4]}, pose: [3.171, 0.430]}
  - {shape: {mesh: {file: meshes/yawed-slot_test3_024_2dof_wall1.stl, scale: 0.001}}, pose: [-1.119, -1.008]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_024_2dof_wall2.stl, scale: 0.001}}, pose: [-1.119, 0.019]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_024_2dof_wall3.stl, scale: 0.001}}, pose: [1.128, -1.012]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_024_2dof_wall4.stl, scale: 0.001}}, pose: [1.128, 0.015]}   # STL in mm
