# slot_test_026: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000026: agent_radius=0.180 shape=stick aspect=5 object=0.673x0.135 walls=2 clearance=0.020 gap=0.400 slot=0.195 wall_thickness=0.373 mesh_walls=stl_mm
name: slot_test_026
bounds: [-3.298, -1.175, 3.298, 1.175]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.522, -0.017]
object:
  shape: {box: [0.673, 0.135, 0.200]}
  start: [-2.023, -0.964]
goal: {center: [2.634, -0.631], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.189, 0.100, 0.4]}, pose: [-3.204, 0.385]}
  - {shape: {box: [1.341, 0.100, 0.4]}, pose: [-2.038, 0.385]}
  - {shape: {box: [0.908, 0.100, 0.4]}, pose: [-0.541, 0.385]}
  - {shape: {box: [0.642, 0.100, 0.4]}, pose: [0.634, 0.385]}
  - {shape: {box: [0.899, 0.100, 0.4]}, pose: [1.777, 0.385]}
  - {shape: {box: [0.671, 0.100, 0.4]}, pose: [2.963, 0.385]}
  - {shape: {mesh: {file: meshes/slot_test_026_wall1.stl, scale: 0.001}}, pose: [-1.182, -0.839]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_026_wall2.stl, scale: 0.001}}, pose: [-1.182, 0.064]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_026_wall3.stl, scale: 0.001}}, pose: [1.142, -0.910]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_026_wall4.stl, scale: 0.001}}, pose: [1.142, -0.008]}   # STL in mm
