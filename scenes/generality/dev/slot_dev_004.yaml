# slot_dev_004: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 4: agent_radius=0.220 shape=stick aspect=2 object=0.676x0.338 walls=1 clearance=0.020 gap=0.480 slot=0.398 wall_thickness=0.376 mesh_walls=stl_mm
name: slot_dev_004
bounds: [-2.348, -1.440, 2.348, 1.440]
robot: robots/disc_agent_r220.urdf
agent_start: [-0.540, -0.594]
object:
  shape: {box: [0.676, 0.338, 0.200]}
  start: [-0.618, -0.110]
goal: {center: [1.493, -0.897], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.037, 0.100, 0.4]}, pose: [-1.829, 0.630]}
  - {shape: {box: [0.613, 0.100, 0.4]}, pose: [-0.524, 0.630]}
  - {shape: {box: [1.298, 0.100, 0.4]}, pose: [0.807, 0.630]}
  - {shape: {box: [0.412, 0.100, 0.4]}, pose: [2.142, 0.630]}
  - {shape: {mesh: {file: meshes/slot_dev_004_wall1.stl, scale: 0.001}}, pose: [-0.030, -0.815]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_004_wall2.stl, scale: 0.001}}, pose: [-0.030, 0.445]}   # STL in mm
