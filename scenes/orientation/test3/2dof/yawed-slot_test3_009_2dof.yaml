# yawed-slot_test3_009: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.781 rad is 0.489 rad from the start yaw -0.292 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000014: agent_radius=0.130 shape=stick aspect=4 object=0.468x0.117 walls=3 clearance=0.038 gap=0.336 slot=0.177 wall_thickness=0.168 mesh_walls=stl_mm yaw=-0.292 goal_yaw=-0.781 yaw_tolerance=0.200
name: yawed-slot_test3_009_2dof
bounds: [-3.212, -0.910, 3.212, 0.910]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.935, 0.011]
object:
  shape: {box: [0.468, 0.117, 0.200]}
  start: [-2.318, -0.447, -0.292]
goal: {center: [2.167, -0.293], size: [0.300, 0.300], yaw: -0.781, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.125, 0.100, 0.4]}, pose: [-3.150, 0.360]}
  - {shape: {box: [0.979, 0.100, 0.4]}, pose: [-2.262, 0.360]}
  - {shape: {box: [0.435, 0.100, 0.4]}, pose: [-1.387, 0.360]}
  - {shape: {box: [0.689, 0.100, 0.4]}, pose: [-0.489, 0.360]}
  - {shape: {box: [0.065, 0.100, 0.4]}, pose: [0.057, 0.360]}
  - {shape: {box: [0.949, 0.100, 0.4]}, pose: [0.900, 0.360]}
  - {shape: {box: [0.306, 0.100, 0.4]}, pose: [1.695, 0.360]}
  - {shape: {box: [1.028, 0.100, 0.4]}, pose: [2.698, 0.360]}
  - {shape: {mesh: {file: meshes/yawed-slot_test3_009_2dof_wall1.stl, scale: 0.001}}, pose: [-1.688, -0.553]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_009_2dof_wall2.stl, scale: 0.001}}, pose: [-1.688, 0.196]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_009_2dof_wall3.stl, scale: 0.001}}, pose: [-0.060, -0.599]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_009_2dof_wall4.stl, scale: 0.001}}, pose: [-0.060, 0.150]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_009_2dof_wall5.stl, scale: 0.001}}, pose: [1.458, -0.557]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_009_2dof_wall6.stl, scale: 0.001}}, pose: [1.458, 0.192]}   # STL in mm
