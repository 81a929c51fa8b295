# slot_test_025: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000025: agent_radius=0.110 shape=stick aspect=4 object=0.451x0.113 walls=4 clearance=0.049 gap=0.318 slot=0.173 wall_thickness=0.151 mesh_walls=stl_mm
name: slot_test_025
bounds: [-3.777, -1.035, 3.777, 1.035]
robot: robots/disc_agent_r110.urdf
agent_start: [-3.022, -0.563]
object:
  shape: {box: [0.451, 0.113, 0.200]}
  start: [-2.955, -0.792]
goal: {center: [3.223, -0.438], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.823, 0.100, 0.4]}, pose: [-3.365, 0.335]}
  - {shape: {box: [0.149, 0.100, 0.4]}, pose: [-2.561, 0.335]}
  - {shape: {box: [0.516, 0.100, 0.4]}, pose: [-2.078, 0.335]}
  - {shape: {box: [0.666, 0.100, 0.4]}, pose: [-1.169, 0.335]}
  - {shape: {box: [0.941, 0.100, 0.4]}, pose: [-0.214, 0.335]}
  - {shape: {box: [0.281, 0.100, 0.4]}, pose: [0.715, 0.335]}
  - {shape: {box: [0.931, 0.100, 0.4]}, pose: [1.472, 0.335]}
  - {shape: {box: [0.151, 0.100, 0.4]}, pose: [2.331, 0.335]}
  - {shape: {box: [0.108, 0.100, 0.4]}, pose: [2.611, 0.335]}
  - {shape: {box: [0.794, 0.100, 0.4]}, pose: [3.380, 0.335]}
  - {shape: {mesh: {file: meshes/slot_test_025_wall1.stl, scale: 0.001}}, pose: [-2.411, -0.596]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_025_wall2.stl, scale: 0.001}}, pose: [-2.411, 0.200]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_025_wall3.stl, scale: 0.001}}, pose: [-0.760, -0.817]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_025_wall4.stl, scale: 0.001}}, pose: [-0.760, -0.021]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_025_wall5.stl, scale: 0.001}}, pose: [0.930, -0.914]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_025_wall6.stl, scale: 0.001}}, pose: [0.930, -0.117]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_025_wall7.stl, scale: 0.001}}, pose: [2.482, -0.554]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_025_wall8.stl, scale: 0.001}}, pose: [2.482, 0.242]}   # STL in mm
