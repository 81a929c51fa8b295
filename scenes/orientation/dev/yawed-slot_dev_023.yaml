# yawed-slot_dev_023: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 68 yaw step(s) of 2.5 deg (grid 0.020 m, 1871367 nodes expanded)
# needs a turn: the goal yaw 1.528 rad is 2.691 rad from the start yaw -2.064 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 45: agent_radius=0.150 shape=stick aspect=5 object=0.637x0.127 walls=2 clearance=0.021 gap=0.342 slot=0.187 wall_thickness=0.337 mesh_walls=stl_mm yaw=-2.064 goal_yaw=1.528 yaw_tolerance=0.200
name: yawed-slot_dev_023
bounds: [-3.002, -1.215, 3.002, 1.215]
robot: robots/disc_agent_yaw_r150.urdf
agent_start: [-2.762, -0.314]
object:
  shape: {box: [0.637, 0.127, 0.200]}
  start: [-2.053, 0.008, -2.064]
goal: {center: [1.767, -0.321], size: [0.300, 0.300], yaw: 1.528, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.700, 0.100, 0.4]}, pose: [-2.652, 0.445]}
  - {shape: {box: [0.808, 0.100, 0.4]}, pose: [-1.556, 0.445]}
  - {shape: {box: [0.321, 0.100, 0.4]}, pose: [-0.654, 0.445]}
  - {shape: {box: [1.087, 0.100, 0.4]}, pose: [0.392, 0.445]}
  - {shape: {box: [0.359, 0.100, 0.4]}, pose: [1.452, 0.445]}
  - {shape: {box: [1.029, 0.100, 0.4]}, pose: [2.487, 0.445]}
  - {shape: {mesh: {file: meshes/yawed-slot_dev_023_wall1.stl, scale: 0.001}}, pose: [-0.983, -1.131]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_023_wall2.stl, scale: 0.001}}, pose: [-0.983, -0.182]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_023_wall3.stl, scale: 0.001}}, pose: [1.104, -0.586]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_023_wall4.stl, scale: 0.001}}, pose: [1.104, 0.362]}   # STL in mm
