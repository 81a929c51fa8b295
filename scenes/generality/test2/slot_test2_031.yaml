# slot_test2_031: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000031: agent_radius=0.140 shape=stick aspect=3 object=0.451x0.150 walls=4 clearance=0.011 gap=0.302 slot=0.210 wall_thickness=0.151 mesh_walls=stl_mm
name: slot_test2_031
bounds: [-4.177, -1.120, 4.177, 1.120]
robot: robots/disc_agent_r140.urdf
agent_start: [-3.789, -0.818]
object:
  shape: {box: [0.451, 0.150, 0.200]}
  start: [-3.257, -0.897]
goal: {center: [3.535, -0.232], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.373, 0.100, 0.4]}, pose: [-3.990, 0.340]}
  - {shape: {box: [0.995, 0.100, 0.4]}, pose: [-3.004, 0.340]}
  - {shape: {box: [0.395, 0.100, 0.4]}, pose: [-2.158, 0.340]}
  - {shape: {box: [0.663, 0.100, 0.4]}, pose: [-1.327, 0.340]}
  - {shape: {box: [0.097, 0.100, 0.4]}, pose: [-0.796, 0.340]}
  - {shape: {box: [1.351, 0.100, 0.4]}, pose: [0.229, 0.340]}
  - {shape: {box: [0.892, 0.100, 0.4]}, pose: [1.502, 0.340]}
  - {shape: {box: [0.236, 0.100, 0.4]}, pose: [2.368, 0.340]}
  - {shape: {box: [0.065, 0.100, 0.4]}, pose: [2.669, 0.340]}
  - {shape: {box: [1.173, 0.100, 0.4]}, pose: [3.590, 0.340]}
  - {shape: {mesh: {file: meshes/slot_test2_031_wall1.stl, scale: 0.001}}, pose: [-2.431, -0.935]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_031_wall2.stl, scale: 0.001}}, pose: [-2.431, -0.075]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_031_wall3.stl, scale: 0.001}}, pose: [-0.920, -0.793]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_031_wall4.stl, scale: 0.001}}, pose: [-0.920, 0.067]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_031_wall5.stl, scale: 0.001}}, pose: [0.981, -0.673]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_031_wall6.stl, scale: 0.001}}, pose: [0.981, 0.188]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_031_wall7.stl, scale: 0.001}}, pose: [2.561, -0.986]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_031_wall8.stl, scale: 0.001}}, pose: [2.561, -0.126]}   # STL in mm
