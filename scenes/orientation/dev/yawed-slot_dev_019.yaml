# yawed-slot_dev_019: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 105 yaw step(s) of 2.5 deg (grid 0.020 m, 1551110 nodes expanded)
# needs a turn: the goal yaw 2.743 rad is 2.116 rad from the start yaw 0.627 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 39: agent_radius=0.130 shape=stick aspect=4 object=0.549x0.137 walls=1 clearance=0.039 gap=0.338 slot=0.197 wall_thickness=0.249 mesh_walls=stl_mm yaw=0.627 goal_yaw=2.743 yaw_tolerance=0.200
name: yawed-slot_dev_019
bounds: [-1.855, -1.215, 1.855, 1.215]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-0.631, -0.444]
object:
  shape: {box: [0.549, 0.137, 0.200]}
  start: [-1.065, -0.784, 0.627]
goal: {center: [1.472, -0.546], size: [0.300, 0.300], yaw: 2.743, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.662, 0.100, 0.4]}, pose: [-1.524, 0.475]}
  - {shape: {box: [0.630, 0.100, 0.4]}, pose: [-0.540, 0.475]}
  - {shape: {box: [1.440, 0.100, 0.4]}, pose: [0.745, 0.475]}
  - {shape: {box: [0.052, 0.100, 0.4]}, pose: [1.828, 0.475]}
  - {shape: {mesh: {file: meshes/yawed-slot_dev_019_wall1.stl, scale: 0.001}}, pose: [-0.100, -0.605]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_019_wall2.stl, scale: 0.001}}, pose: [-0.100, 0.363]}   # STL in mm
