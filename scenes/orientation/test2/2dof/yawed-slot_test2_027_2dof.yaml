# yawed-slot_test2_027: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.916 rad is 2.233 rad from the start yaw -3.134 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000046: agent_radius=0.110 shape=stick aspect=4 object=0.394x0.099 walls=3 clearance=0.042 gap=0.304 slot=0.159 wall_thickness=0.094 mesh_walls=stl_mm yaw=-3.134 goal_yaw=0.916 yaw_tolerance=0.200
name: yawed-slot_test2_027_2dof
bounds: [-2.986, -1.005, 2.986, 1.005]
robot: robots/disc_agent_r110.urdf
agent_start: [-2.664, -0.661]
object:
  shape: {box: [0.394, 0.099, 0.200]}
  start: [-2.168, -0.183, -3.134]
goal: {center: [1.849, 0.061], size: [0.300, 0.300], yaw: 0.916, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.375, 0.100, 0.4]}, pose: [-2.799, 0.365]}
  - {shape: {box: [0.771, 0.100, 0.4]}, pose: [-1.922, 0.365]}
  - {shape: {box: [0.481, 0.100, 0.4]}, pose: [-1.202, 0.365]}
  - {shape: {box: [0.445, 0.100, 0.4]}, pose: [-0.435, 0.365]}
  - {shape: {box: [0.696, 0.100, 0.4]}, pose: [0.230, 0.365]}
  - {shape: {box: [0.400, 0.100, 0.4]}, pose: [1.082, 0.365]}
  - {shape: {box: [0.104, 0.100, 0.4]}, pose: [1.428, 0.365]}
  - {shape: {box: [1.202, 0.100, 0.4]}, pose: [2.385, 0.365]}
  - {shape: {mesh: {file: meshes/yawed-slot_test2_027_2dof_wall1.stl, scale: 0.001}}, pose: [-1.489, -0.721]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_027_2dof_wall2.stl, scale: 0.001}}, pose: [-1.489, 0.068]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_027_2dof_wall3.stl, scale: 0.001}}, pose: [-0.165, -0.659]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_027_2dof_wall4.stl, scale: 0.001}}, pose: [-0.165, 0.131]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_027_2dof_wall5.stl, scale: 0.001}}, pose: [1.329, -0.634]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_027_2dof_wall6.stl, scale: 0.001}}, pose: [1.329, 0.155]}   # STL in mm
