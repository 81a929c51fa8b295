# slot_test_029: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000029: agent_radius=0.250 shape=stick aspect=3 object=0.677x0.226 walls=3 clearance=0.023 gap=0.546 slot=0.286 wall_thickness=0.377 mesh_walls=stl_mm
name: slot_test_029
bounds: [-5.251, -1.395, 5.251, 1.395]
robot: robots/disc_agent_r250.urdf
agent_start: [-4.183, -0.856]
object:
  shape: {box: [0.677, 0.226, 0.200]}
  start: [-3.622, -0.091]
goal: {center: [3.194, -0.141], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.451, 0.100, 0.4]}, pose: [-4.525, 0.585]}
  - {shape: {box: [0.313, 0.100, 0.4]}, pose: [-3.097, 0.585]}
  - {shape: {box: [0.575, 0.100, 0.4]}, pose: [-2.276, 0.585]}
  - {shape: {box: [1.189, 0.100, 0.4]}, pose: [-0.848, 0.585]}
  - {shape: {box: [1.620, 0.100, 0.4]}, pose: [0.933, 0.585]}
  - {shape: {box: [0.124, 0.100, 0.4]}, pose: [2.351, 0.585]}
  - {shape: {box: [0.191, 0.100, 0.4]}, pose: [2.886, 0.585]}
  - {shape: {box: [1.723, 0.100, 0.4]}, pose: [4.389, 0.585]}
  - {shape: {mesh: {file: meshes/slot_test_029_wall1.stl, scale: 0.001}}, pose: [-2.752, -0.836]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_029_wall2.stl, scale: 0.001}}, pose: [-2.752, 0.322]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_029_wall3.stl, scale: 0.001}}, pose: [-0.065, -0.801]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_029_wall4.stl, scale: 0.001}}, pose: [-0.065, 0.357]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_029_wall5.stl, scale: 0.001}}, pose: [2.602, -1.167]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_029_wall6.stl, scale: 0.001}}, pose: [2.602, -0.010]}   # STL in mm
