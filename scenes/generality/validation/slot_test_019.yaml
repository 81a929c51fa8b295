# slot_test_019: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000019: agent_radius=0.180 shape=stick aspect=5 object=0.808x0.162 walls=1 clearance=0.033 gap=0.426 slot=0.222 wall_thickness=0.508 mesh_walls=stl_mm
name: slot_test_019
bounds: [-2.299, -1.180, 2.299, 1.180]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.882, 0.140]
object:
  shape: {box: [0.808, 0.162, 0.200]}
  start: [-1.149, -0.681]
goal: {center: [1.470, -0.226], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.518, 0.100, 0.4]}, pose: [-2.040, 0.400]}
  - {shape: {box: [0.966, 0.100, 0.4]}, pose: [-0.872, 0.400]}
  - {shape: {box: [0.367, 0.100, 0.4]}, pose: [0.302, 0.400]}
  - {shape: {box: [1.387, 0.100, 0.4]}, pose: [1.606, 0.400]}
  - {shape: {mesh: {file: meshes/slot_test_019_wall1.stl, scale: 0.001}}, pose: [-0.135, -0.670]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_019_wall2.stl, scale: 0.001}}, pose: [-0.135, 0.256]}   # STL in mm
