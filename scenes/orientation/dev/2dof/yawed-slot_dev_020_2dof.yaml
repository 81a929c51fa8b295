# yawed-slot_dev_020: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.700 rad is 2.388 rad from the start yaw 2.195 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 41: agent_radius=0.110 shape=stick aspect=3 object=0.360x0.120 walls=3 clearance=0.022 gap=0.264 slot=0.180 wall_thickness=0.060 mesh_walls=stl_mm yaw=2.195 goal_yaw=-1.700 yaw_tolerance=0.200
name: yawed-slot_dev_020_2dof
bounds: [-2.515, -1.115, 2.515, 1.115]
robot: robots/disc_agent_r110.urdf
agent_start: [-2.205, -0.888]
object:
  shape: {box: [0.360, 0.120, 0.200]}
  start: [-1.844, -0.561, 2.195]
goal: {center: [2.178, 0.027], size: [0.300, 0.300], yaw: -1.700, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.096, 0.100, 0.4]}, pose: [-2.467, 0.485]}
  - {shape: {box: [1.030, 0.100, 0.4]}, pose: [-1.640, 0.485]}
  - {shape: {box: [0.274, 0.100, 0.4]}, pose: [-0.928, 0.485]}
  - {shape: {box: [0.612, 0.100, 0.4]}, pose: [-0.221, 0.485]}
  - {shape: {box: [0.545, 0.100, 0.4]}, pose: [0.418, 0.485]}
  - {shape: {box: [0.331, 0.100, 0.4]}, pose: [1.120, 0.485]}
  - {shape: {box: [0.849, 0.100, 0.4]}, pose: [1.769, 0.485]}
  - {shape: {box: [0.057, 0.100, 0.4]}, pose: [2.487, 0.485]}
  - {shape: {mesh: {file: meshes/yawed-slot_dev_020_2dof_wall1.stl, scale: 0.001}}, pose: [-1.095, -0.775]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_020_2dof_wall2.stl, scale: 0.001}}, pose: [-1.095, 0.140]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_020_2dof_wall3.stl, scale: 0.001}}, pose: [0.115, -0.755]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_020_2dof_wall4.stl, scale: 0.001}}, pose: [0.115, 0.160]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_020_2dof_wall5.stl, scale: 0.001}}, pose: [1.315, -0.744]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_020_2dof_wall6.stl, scale: 0.001}}, pose: [1.315, 0.171]}   # STL in mm
