# slot_test_050: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000050: agent_radius=0.170 shape=stick aspect=3 object=0.598x0.199 walls=4 clearance=0.048 gap=0.436 slot=0.259 wall_thickness=0.298 mesh_walls=stl_mm
name: slot_test_050
bounds: [-5.076, -1.315, 5.076, 1.315]
robot: robots/disc_agent_r170.urdf
agent_start: [-4.455, 0.084]
object:
  shape: {box: [0.598, 0.199, 0.200]}
  start: [-3.975, -1.043]
goal: {center: [4.315, -1.075], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.730, 0.100, 0.4]}, pose: [-4.711, 0.555]}
  - {shape: {box: [0.524, 0.100, 0.4]}, pose: [-3.648, 0.555]}
  - {shape: {box: [0.380, 0.100, 0.4]}, pose: [-2.898, 0.555]}
  - {shape: {box: [0.924, 0.100, 0.4]}, pose: [-1.810, 0.555]}
  - {shape: {box: [0.533, 0.100, 0.4]}, pose: [-0.784, 0.555]}
  - {shape: {box: [0.891, 0.100, 0.4]}, pose: [0.364, 0.555]}
  - {shape: {box: [1.277, 0.100, 0.4]}, pose: [1.746, 0.555]}
  - {shape: {box: [0.127, 0.100, 0.4]}, pose: [2.885, 0.555]}
  - {shape: {box: [0.773, 0.100, 0.4]}, pose: [3.633, 0.555]}
  - {shape: {box: [0.621, 0.100, 0.4]}, pose: [4.765, 0.555]}
  - {shape: {mesh: {file: meshes/slot_test_050_wall1.stl, scale: 0.001}}, pose: [-3.237, -1.045]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_050_wall2.stl, scale: 0.001}}, pose: [-3.237, 0.044]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_050_wall3.stl, scale: 0.001}}, pose: [-1.199, -0.868]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_050_wall4.stl, scale: 0.001}}, pose: [-1.199, 0.222]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_050_wall5.stl, scale: 0.001}}, pose: [0.959, -0.992]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_050_wall6.stl, scale: 0.001}}, pose: [0.959, 0.097]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_050_wall7.stl, scale: 0.001}}, pose: [3.097, -0.823]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_050_wall8.stl, scale: 0.001}}, pose: [3.097, 0.267]}   # STL in mm
