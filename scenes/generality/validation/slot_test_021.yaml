# slot_test_021: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000021: agent_radius=0.100 shape=stick aspect=5 object=0.377x0.075 walls=2 clearance=0.028 gap=0.256 slot=0.135 wall_thickness=0.077 mesh_walls=stl_mm
name: slot_test_021
bounds: [-2.107, -1.060, 2.107, 1.060]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.121, -0.675]
object:
  shape: {box: [0.377, 0.075, 0.200]}
  start: [-0.928, -0.395]
goal: {center: [1.521, 0.068], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.313, 0.100, 0.4]}, pose: [-1.951, 0.430]}
  - {shape: {box: [0.981, 0.100, 0.4]}, pose: [-1.048, 0.430]}
  - {shape: {box: [0.162, 0.100, 0.4]}, pose: [-0.399, 0.430]}
  - {shape: {box: [0.772, 0.100, 0.4]}, pose: [0.324, 0.430]}
  - {shape: {box: [0.660, 0.100, 0.4]}, pose: [1.117, 0.430]}
  - {shape: {box: [0.404, 0.100, 0.4]}, pose: [1.905, 0.430]}
  - {shape: {mesh: {file: meshes/slot_test_021_wall1.stl, scale: 0.001}}, pose: [-0.519, -0.904]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_021_wall2.stl, scale: 0.001}}, pose: [-0.519, -0.066]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_021_wall3.stl, scale: 0.001}}, pose: [0.748, -0.580]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_021_wall4.stl, scale: 0.001}}, pose: [0.748, 0.258]}   # STL in mm
