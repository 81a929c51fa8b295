# slot_dev_015: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 15: agent_radius=0.180 shape=stick aspect=4 object=0.656x0.164 walls=4 clearance=0.048 gap=0.456 slot=0.224 wall_thickness=0.356 mesh_walls=stl_mm
name: slot_dev_015
bounds: [-5.282, -1.175, 5.282, 1.175]
robot: robots/disc_agent_r180.urdf
agent_start: [-3.708, -0.839]
object:
  shape: {box: [0.656, 0.164, 0.200]}
  start: [-4.443, -0.708]
goal: {center: [4.356, -0.496], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.784, 0.100, 0.4]}, pose: [-4.890, 0.345]}
  - {shape: {box: [0.650, 0.100, 0.4]}, pose: [-3.717, 0.345]}
  - {shape: {box: [0.464, 0.100, 0.4]}, pose: [-2.804, 0.345]}
  - {shape: {box: [0.830, 0.100, 0.4]}, pose: [-1.701, 0.345]}
  - {shape: {box: [0.166, 0.100, 0.4]}, pose: [-0.847, 0.345]}
  - {shape: {box: [1.118, 0.100, 0.4]}, pose: [0.251, 0.345]}
  - {shape: {box: [0.331, 0.100, 0.4]}, pose: [1.332, 0.345]}
  - {shape: {box: [1.133, 0.100, 0.4]}, pose: [2.519, 0.345]}
  - {shape: {box: [0.261, 0.100, 0.4]}, pose: [3.572, 0.345]}
  - {shape: {box: [1.123, 0.100, 0.4]}, pose: [4.720, 0.345]}
  - {shape: {mesh: {file: meshes/slot_dev_015_wall1.stl, scale: 0.001}}, pose: [-3.214, -0.719]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_015_wall2.stl, scale: 0.001}}, pose: [-3.214, 0.178]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_015_wall3.stl, scale: 0.001}}, pose: [-1.108, -0.642]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_015_wall4.stl, scale: 0.001}}, pose: [-1.108, 0.256]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_015_wall5.stl, scale: 0.001}}, pose: [0.988, -1.052]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_015_wall6.stl, scale: 0.001}}, pose: [0.988, -0.155]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_015_wall7.stl, scale: 0.001}}, pose: [3.264, -0.670]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_015_wall8.stl, scale: 0.001}}, pose: [3.264, 0.227]}   # STL in mm
