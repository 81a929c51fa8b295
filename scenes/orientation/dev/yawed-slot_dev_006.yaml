# yawed-slot_dev_006: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 65 yaw step(s) of 2.5 deg (grid 0.020 m, 2087790 nodes expanded)
# needs a turn: the goal yaw -1.397 rad is 2.653 rad from the start yaw 1.256 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 7: agent_radius=0.250 shape=stick aspect=2 object=0.663x0.332 walls=1 clearance=0.038 gap=0.576 slot=0.392 wall_thickness=0.363 mesh_walls=stl_mm yaw=1.256 goal_yaw=-1.397 yaw_tolerance=0.200
name: yawed-slot_dev_006
bounds: [-2.551, -1.610, 2.551, 1.610]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-1.955, -0.103]
object:
  shape: {box: [0.663, 0.332, 0.200]}
  start: [-1.413, -1.225, 1.256]
goal: {center: [2.139, -0.478], size: [0.300, 0.300], yaw: -1.397, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.180, 0.100, 0.4]}, pose: [-2.462, 0.620]}
  - {shape: {box: [1.674, 0.100, 0.4]}, pose: [-0.958, 0.620]}
  - {shape: {box: [0.312, 0.100, 0.4]}, pose: [0.397, 0.620]}
  - {shape: {box: [1.422, 0.100, 0.4]}, pose: [1.840, 0.620]}
  - {shape: {mesh: {file: meshes/yawed-slot_dev_006_wall1.stl, scale: 0.001}}, pose: [0.060, -1.280]}   # STL in mm
  - {shape: {mesh: {file: meshes/yawed-slot_dev_006_wall2.stl, scale: 0.001}}, pose: [0.060, 0.056]}   # STL in mm
