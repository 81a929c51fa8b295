# slot_test_007: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000007: agent_radius=0.170 shape=stick aspect=5 object=1.196x0.239 walls=2 clearance=0.019 gap=0.378 slot=0.299 wall_thickness=0.896 mesh_walls=stl_mm
name: slot_test_007
bounds: [-4.426, -1.030, 4.426, 1.030]
robot: robots/disc_agent_r170.urdf
agent_start: [-3.679, -0.429]
object:
  shape: {box: [1.196, 0.239, 0.200]}
  start: [-3.312, -0.766]
goal: {center: [2.887, -0.642], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.561, 0.100, 0.4]}, pose: [-3.646, 0.360]}
  - {shape: {box: [0.271, 0.100, 0.4]}, pose: [-2.352, 0.360]}
  - {shape: {box: [1.025, 0.100, 0.4]}, pose: [-0.808, 0.360]}
  - {shape: {box: [0.957, 0.100, 0.4]}, pose: [0.561, 0.360]}
  - {shape: {box: [1.774, 0.100, 0.4]}, pose: [2.823, 0.360]}
  - {shape: {box: [0.338, 0.100, 0.4]}, pose: [4.257, 0.360]}
  - {shape: {mesh: {file: meshes/slot_test_007_wall1.stl, scale: 0.001}}, pose: [-1.768, -0.738]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_007_wall2.stl, scale: 0.001}}, pose: [-1.768, 0.132]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_007_wall3.stl, scale: 0.001}}, pose: [1.488, -0.856]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_007_wall4.stl, scale: 0.001}}, pose: [1.488, 0.013]}   # STL in mm
