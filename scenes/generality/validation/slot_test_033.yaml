# slot_test_033: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000033: agent_radius=0.190 shape=stick aspect=5 object=1.056x0.211 walls=2 clearance=0.041 gap=0.462 slot=0.271 wall_thickness=0.756 mesh_walls=stl_mm
name: slot_test_033
bounds: [-4.436, -1.390, 4.436, 1.390]
robot: robots/disc_agent_r190.urdf
agent_start: [-3.115, 0.097]
object:
  shape: {box: [1.056, 0.211, 0.200]}
  start: [-3.219, -0.787]
goal: {center: [2.680, -1.075], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.892, 0.100, 0.4]}, pose: [-3.490, 0.470]}
  - {shape: {box: [0.116, 0.100, 0.4]}, pose: [-2.024, 0.470]}
  - {shape: {box: [1.150, 0.100, 0.4]}, pose: [-0.635, 0.470]}
  - {shape: {box: [0.788, 0.100, 0.4]}, pose: [0.796, 0.470]}
  - {shape: {box: [1.829, 0.100, 0.4]}, pose: [2.861, 0.470]}
  - {shape: {box: [0.199, 0.100, 0.4]}, pose: [4.337, 0.470]}
  - {shape: {mesh: {file: meshes/slot_test_033_wall1.stl, scale: 0.001}}, pose: [-1.588, -1.244]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_033_wall2.stl, scale: 0.001}}, pose: [-1.588, -0.153]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_033_wall3.stl, scale: 0.001}}, pose: [1.568, -0.732]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_033_wall4.stl, scale: 0.001}}, pose: [1.568, 0.358]}   # STL in mm
