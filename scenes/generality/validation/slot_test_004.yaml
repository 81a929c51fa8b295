# slot_test_004: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000004: agent_radius=0.210 shape=stick aspect=2 object=0.563x0.282 walls=1 clearance=0.038 gap=0.496 slot=0.342 wall_thickness=0.263 mesh_walls=stl_mm
name: slot_test_004
bounds: [-2.131, -1.315, 2.131, 1.315]
robot: robots/disc_agent_r210.urdf
agent_start: [-0.206, -0.377]
object:
  shape: {box: [0.563, 0.282, 0.200]}
  start: [-0.367, 0.136]
goal: {center: [1.462, -0.034], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.742, 0.100, 0.4]}, pose: [-1.760, 0.385]}
  - {shape: {box: [0.962, 0.100, 0.4]}, pose: [-0.412, 0.385]}
  - {shape: {box: [0.722, 0.100, 0.4]}, pose: [0.692, 0.385]}
  - {shape: {box: [0.582, 0.100, 0.4]}, pose: [1.841, 0.385]}
  - {shape: {mesh: {file: meshes/slot_test_004_wall1.stl, scale: 0.001}}, pose: [0.200, -1.052]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_004_wall2.stl, scale: 0.001}}, pose: [0.200, -0.006]}   # STL in mm
