# slot_test_030: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000030: agent_radius=0.120 shape=stick aspect=4 object=0.399x0.100 walls=4 clearance=0.030 gap=0.300 slot=0.160 wall_thickness=0.099 mesh_walls=stl_mm
name: slot_test_030
bounds: [-3.893, -0.890, 3.893, 0.890]
robot: robots/disc_agent_r120.urdf
agent_start: [-3.551, -0.368]
object:
  shape: {box: [0.399, 0.100, 0.200]}
  start: [-2.675, -0.781]
goal: {center: [3.213, -0.283], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.777, 0.100, 0.4]}, pose: [-3.505, 0.330]}
  - {shape: {box: [0.403, 0.100, 0.4]}, pose: [-2.615, 0.330]}
  - {shape: {box: [0.414, 0.100, 0.4]}, pose: [-2.107, 0.330]}
  - {shape: {box: [0.546, 0.100, 0.4]}, pose: [-1.327, 0.330]}
  - {shape: {box: [0.185, 0.100, 0.4]}, pose: [-0.863, 0.330]}
  - {shape: {box: [1.185, 0.100, 0.4]}, pose: [0.122, 0.330]}
  - {shape: {box: [0.357, 0.100, 0.4]}, pose: [0.992, 0.330]}
  - {shape: {box: [0.973, 0.100, 0.4]}, pose: [1.957, 0.330]}
  - {shape: {box: [0.498, 0.100, 0.4]}, pose: [2.792, 0.330]}
  - {shape: {box: [0.552, 0.100, 0.4]}, pose: [3.617, 0.330]}
  - {shape: {mesh: {file: meshes/slot_test_030_wall1.stl, scale: 0.001}}, pose: [-2.364, -0.803]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_030_wall2.stl, scale: 0.001}}, pose: [-2.364, -0.089]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_030_wall3.stl, scale: 0.001}}, pose: [-1.005, -0.654]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_030_wall4.stl, scale: 0.001}}, pose: [-1.005, 0.061]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_030_wall5.stl, scale: 0.001}}, pose: [0.764, -0.599]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_030_wall6.stl, scale: 0.001}}, pose: [0.764, 0.116]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_030_wall7.stl, scale: 0.001}}, pose: [2.494, -0.542]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_030_wall8.stl, scale: 0.001}}, pose: [2.494, 0.173]}   # STL in mm
