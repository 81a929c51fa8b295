# yawed-slot_dev_028: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.25, 151 yaw step(s) of 2.5 deg (grid 0.020 m, 3446283 nodes expanded)
# needs a turn: the goal yaw -0.403 rad is 1.394 rad from the start yaw -1.797 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 51: agent_radius=0.180 shape=stick aspect=2 object=0.518x0.259 walls=2 clearance=0.025 gap=0.410 slot=0.319 wall_thickness=0.218 mesh_walls=stl_mm yaw=-1.797 goal_yaw=-0.403 yaw_tolerance=0.200
name: yawed-slot_dev_028
bounds: [-2.838, -1.165, 2.838, 1.165]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-2.637, -0.101]
object:
  shape: {box: [0.518, 0.259, 0.200]}
  start: [-1.992, -0.262, -1.797]
goal: {center: [1.889, -0.447], size: [0.300, 0.300], yaw: -0.403, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.626, 0.100, 0.4]}, pose: [-2.525, 0.505]}
  - {shape: {box: [0.544, 0.100, 0.4]}, pose: [-1.530, 0.505]}
  - {shape: {box: [1.086, 0.100, 0.4]}, pose: [-0.497, 0.505]}
  - {shape: {box: [0.384, 0.100, 0.4]}, pose: [0.648, 0.505]}
  - {shape: {box: [1.212, 0.100, 0.4]}, pose: [1.664, 0.505]}
  - {shape: {box: [0.158, 0.100, 0.4]}, pose: [2.759, 0.505]}
  - {shape: {mesh: {file: meshes/yawed-slot_dev_028_wall1.stl, scale: 0.001}}, pose: [-1.149, -0.759]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_028_wall2.stl, scale: 0.001}}, pose: [-1.149, 0.260]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_028_wall3.stl, scale: 0.001}}, pose: [0.949, -0.952]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_028_wall4.stl, scale: 0.001}}, pose: [0.949, 0.068]}   # STL in mm
