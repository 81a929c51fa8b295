# slot_test_028: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000028: agent_radius=0.130 shape=stick aspect=3 object=0.458x0.153 walls=4 clearance=0.029 gap=0.318 slot=0.213 wall_thickness=0.158 mesh_walls=stl_mm
name: slot_test_028
bounds: [-4.251, -1.085, 4.251, 1.085]
robot: robots/disc_agent_r130.urdf
agent_start: [-3.021, -0.749]
object:
  shape: {box: [0.458, 0.153, 0.200]}
  start: [-3.653, 0.159]
goal: {center: [2.976, -0.293], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.136, 0.100, 0.4]}, pose: [-3.683, 0.425]}
  - {shape: {box: [0.076, 0.100, 0.4]}, pose: [-2.759, 0.425]}
  - {shape: {box: [0.898, 0.100, 0.4]}, pose: [-2.114, 0.425]}
  - {shape: {box: [0.434, 0.100, 0.4]}, pose: [-1.130, 0.425]}
  - {shape: {box: [0.667, 0.100, 0.4]}, pose: [-0.421, 0.425]}
  - {shape: {box: [0.565, 0.100, 0.4]}, pose: [0.513, 0.425]}
  - {shape: {box: [0.905, 0.100, 0.4]}, pose: [1.405, 0.425]}
  - {shape: {box: [0.347, 0.100, 0.4]}, pose: [2.349, 0.425]}
  - {shape: {box: [0.241, 0.100, 0.4]}, pose: [2.801, 0.425]}
  - {shape: {box: [1.011, 0.100, 0.4]}, pose: [3.745, 0.425]}
  - {shape: {mesh: {file: meshes/slot_test_028_wall1.stl, scale: 0.001}}, pose: [-2.642, -0.871]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_028_wall2.stl, scale: 0.001}}, pose: [-2.642, 0.016]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_028_wall3.stl, scale: 0.001}}, pose: [-0.834, -0.731]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_028_wall4.stl, scale: 0.001}}, pose: [-0.834, 0.155]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_028_wall5.stl, scale: 0.001}}, pose: [0.874, -0.812]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_028_wall6.stl, scale: 0.001}}, pose: [0.874, 0.075]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_028_wall7.stl, scale: 0.001}}, pose: [2.602, -0.805]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_028_wall8.stl, scale: 0.001}}, pose: [2.602, 0.082]}   # STL in mm
