# yawed-slot_test2_004: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.458 rad is 2.274 rad from the start yaw -1.816 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000008: agent_radius=0.120 shape=stick aspect=4 object=0.459x0.115 walls=1 clearance=0.022 gap=0.284 slot=0.175 wall_thickness=0.159 mesh_walls=stl_mm yaw=-1.816 goal_yaw=0.458 yaw_tolerance=0.200
name: yawed-slot_test2_004_2dof
bounds: [-1.710, -0.960, 1.710, 0.960]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.270, -0.057]
object:
  shape: {box: [0.459, 0.115, 0.200]}
  start: [-0.417, -0.543, -1.816]
goal: {center: [0.483, -0.249], size: [0.300, 0.300], yaw: 0.458, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.561, 0.100, 0.4]}, pose: [-1.429, 0.430]}
  - {shape: {box: [0.805, 0.100, 0.4]}, pose: [-0.462, 0.430]}
  - {shape: {box: [1.155, 0.100, 0.4]}, pose: [0.677, 0.430]}
  - {shape: {box: [0.171, 0.100, 0.4]}, pose: [1.624, 0.430]}
  - {shape: {mesh: {file: meshes/yawed-slot_test2_004_2dof_wall1.stl, scale: 0.001}}, pose: [0.020, -0.555]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_test2_004_2dof_wall2.stl, scale: 0.001}}, pose: [0.020, 0.253]}   # STL in mm
