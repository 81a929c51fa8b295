# yawed-slot_dev_030: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 22 yaw step(s) of 2.5 deg (grid 0.020 m, 941872 nodes expanded)
# needs a turn: the goal yaw -0.646 rad is 0.695 rad from the start yaw -1.341 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 56: agent_radius=0.180 shape=stick aspect=2 object=0.489x0.245 walls=1 clearance=0.032 gap=0.424 slot=0.305 wall_thickness=0.189 mesh_walls=stl_mm yaw=-1.341 goal_yaw=-0.646 yaw_tolerance=0.200
name: yawed-slot_dev_030
bounds: [-1.760, -1.200, 1.760, 1.200]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-1.137, -0.693]
object:
  shape: {box: [0.489, 0.245, 0.200]}
  start: [-0.550, -0.174, -1.341]
goal: {center: [1.411, -0.725], size: [0.300, 0.300], yaw: -0.646, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [1.035, 0.100, 0.4]}, pose: [-1.242, 0.330]}
  - {shape: {box: [0.151, 0.100, 0.4]}, pose: [-0.225, 0.330]}
  - {shape: {box: [0.473, 0.100, 0.4]}, pose: [0.276, 0.330]}
  - {shape: {box: [0.823, 0.100, 0.4]}, pose: [1.348, 0.330]}
  - {shape: {mesh: {file: meshes/yawed-slot_dev_030_wall1.stl, scale: 0.001}}, pose: [-0.055, -0.795]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_030_wall2.stl, scale: 0.001}}, pose: [-0.055, 0.148]}   # STL in mm
