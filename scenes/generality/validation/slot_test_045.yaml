# slot_test_045: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000045: agent_radius=0.200 shape=stick aspect=3 object=0.777x0.259 walls=3 clearance=0.037 gap=0.474 slot=0.319 wall_thickness=0.477 mesh_walls=stl_mm
name: slot_test_045
bounds: [-4.886, -1.425, 4.886, 1.425]
robot: robots/disc_agent_r200.urdf
agent_start: [-4.221, -0.362]
object:
  shape: {box: [0.777, 0.259, 0.200]}
  start: [-3.398, -0.095]
goal: {center: [4.383, 0.198], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.401, 0.100, 0.4]}, pose: [-4.685, 0.545]}
  - {shape: {box: [1.065, 0.100, 0.4]}, pose: [-3.478, 0.545]}
  - {shape: {box: [0.319, 0.100, 0.4]}, pose: [-2.309, 0.545]}
  - {shape: {box: [1.427, 0.100, 0.4]}, pose: [-0.962, 0.545]}
  - {shape: {box: [1.071, 0.100, 0.4]}, pose: [0.764, 0.545]}
  - {shape: {box: [0.685, 0.100, 0.4]}, pose: [2.116, 0.545]}
  - {shape: {box: [0.054, 0.100, 0.4]}, pose: [2.963, 0.545]}
  - {shape: {box: [1.422, 0.100, 0.4]}, pose: [4.175, 0.545]}
  - {shape: {mesh: {file: meshes/slot_test_045_wall1.stl, scale: 0.001}}, pose: [-2.707, -0.826]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_045_wall2.stl, scale: 0.001}}, pose: [-2.707, 0.343]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_045_wall3.stl, scale: 0.001}}, pose: [-0.010, -1.135]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_045_wall4.stl, scale: 0.001}}, pose: [-0.010, 0.035]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_045_wall5.stl, scale: 0.001}}, pose: [2.697, -1.055]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_045_wall6.stl, scale: 0.001}}, pose: [2.697, 0.114]}   # STL in mm
