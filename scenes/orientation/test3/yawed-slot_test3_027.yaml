# yawed-slot_test3_027: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 94 yaw step(s) of 2.5 deg (grid 0.020 m, 1332173 nodes expanded)
# needs a turn: the goal yaw 3.000 rad is 2.001 rad from the start yaw 0.999 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000042: agent_radius=0.190 shape=stick aspect=4 object=0.512x0.128 walls=1 clearance=0.040 gap=0.460 slot=0.188 wall_thickness=0.212 mesh_walls=stl_mm yaw=0.999 goal_yaw=3.000 yaw_tolerance=0.200
name: yawed-slot_test3_027
bounds: [-1.961, -1.090, 1.961, 1.090]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-1.294, -0.175]
object:
  shape: {box: [0.512, 0.128, 0.200]}
  start: [-1.196, -0.582, 0.999]
goal: {center: [1.141, -0.059], size: [0.300, 0.300], yaw: 3.000, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [1.019, 0.100, 0.4]}, pose: [-1.451, 0.340]}
  - {shape: {box: [0.411, 0.100, 0.4]}, pose: [-0.276, 0.340]}
  - {shape: {box: [0.906, 0.100, 0.4]}, pose: [0.594, 0.340]}
  - {shape: {box: [0.454, 0.100, 0.4]}, pose: [1.734, 0.340]}
  - {shape: {mesh: {file: meshes/yawed-slot_test3_027_wall1.stl, scale: 0.001}}, pose: [0.035, -0.943]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test3_027_wall2.stl, scale: 0.001}}, pose: [0.035, -0.109]}   # STL in mm
