# yawed-slot_dev_018: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 83 yaw step(s) of 2.5 deg (grid 0.020 m, 1824284 nodes expanded)
# needs a turn: the goal yaw -2.390 rad is 2.912 rad from the start yaw 0.522 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 35: agent_radius=0.170 shape=stick aspect=2 object=0.472x0.236 walls=2 clearance=0.036 gap=0.412 slot=0.296 wall_thickness=0.172 mesh_walls=stl_mm yaw=0.522 goal_yaw=-2.390 yaw_tolerance=0.200
name: yawed-slot_dev_018
bounds: [-2.687, -1.335, 2.687, 1.335]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-2.486, -0.847]
object:
  shape: {box: [0.472, 0.236, 0.200]}
  start: [-1.881, -0.279, 0.522]
goal: {center: [2.025, 0.299], size: [0.300, 0.300], yaw: -2.390, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.863, 0.100, 0.4]}, pose: [-2.255, 0.555]}
  - {shape: {box: [0.245, 0.100, 0.4]}, pose: [-1.289, 0.555]}
  - {shape: {box: [0.682, 0.100, 0.4]}, pose: [-0.654, 0.555]}
  - {shape: {box: [0.506, 0.100, 0.4]}, pose: [0.352, 0.555]}
  - {shape: {box: [0.483, 0.100, 0.4]}, pose: [1.018, 0.555]}
  - {shape: {box: [1.015, 0.100, 0.4]}, pose: [2.180, 0.555]}
  - {shape: {mesh: {file: meshes/yawed-slot_dev_018_wall1.stl, scale: 0.001}}, pose: [-1.081, -0.742]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_018_wall2.stl, scale: 0.001}}, pose: [-1.081, 0.376]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_018_wall3.stl, scale: 0.001}}, pose: [0.691, -0.734]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_018_wall4.stl, scale: 0.001}}, pose: [0.691, 0.384]}   # STL in mm
