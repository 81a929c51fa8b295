# slot_dev_022: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 22: agent_radius=0.140 shape=stick aspect=3 object=0.469x0.156 walls=2 clearance=0.020 gap=0.320 slot=0.216 wall_thickness=0.169 mesh_walls=stl_mm
name: slot_dev_022
bounds: [-2.819, -0.925, 2.819, 0.925]
robot: robots/disc_agent_r140.urdf
agent_start: [-2.449, -0.182]
object:
  shape: {box: [0.469, 0.156, 0.200]}
  start: [-1.592, -0.037]
goal: {center: [2.000, -0.705], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.529, 0.100, 0.4]}, pose: [-2.554, 0.265]}
  - {shape: {box: [0.941, 0.100, 0.4]}, pose: [-1.499, 0.265]}
  - {shape: {box: [1.091, 0.100, 0.4]}, pose: [-0.314, 0.265]}
  - {shape: {box: [0.409, 0.100, 0.4]}, pose: [0.755, 0.265]}
  - {shape: {box: [1.126, 0.100, 0.4]}, pose: [1.692, 0.265]}
  - {shape: {box: [0.244, 0.100, 0.4]}, pose: [2.697, 0.265]}
  - {shape: {mesh: {file: meshes/slot_dev_022_wall1.stl, scale: 0.001}}, pose: [-0.944, -0.540]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_022_wall2.stl, scale: 0.001}}, pose: [-0.944, 0.188]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_022_wall3.stl, scale: 0.001}}, pose: [1.045, -0.571]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_022_wall4.stl, scale: 0.001}}, pose: [1.045, 0.157]}   # STL in mm
