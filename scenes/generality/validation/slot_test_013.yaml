# slot_test_013: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000013: agent_radius=0.180 shape=stick aspect=4 object=0.925x0.231 walls=1 clearance=0.027 gap=0.414 slot=0.291 wall_thickness=0.625 mesh_walls=stl_mm
name: slot_test_013
bounds: [-2.598, -1.230, 2.598, 1.230]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.193, -0.655]
object:
  shape: {box: [0.925, 0.231, 0.200]}
  start: [-1.088, -1.003]
goal: {center: [0.799, 0.059], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.960, 0.100, 0.4]}, pose: [-2.118, 0.550]}
  - {shape: {box: [0.796, 0.100, 0.4]}, pose: [-0.826, 0.550]}
  - {shape: {box: [0.050, 0.100, 0.4]}, pose: [0.223, 0.550]}
  - {shape: {box: [1.936, 0.100, 0.4]}, pose: [1.630, 0.550]}
  - {shape: {mesh: {file: meshes/slot_test_013_wall1.stl, scale: 0.001}}, pose: [-0.115, -0.704]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_013_wall2.stl, scale: 0.001}}, pose: [-0.115, 0.356]}   # STL in mm
