# slot_test_005: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000005: agent_radius=0.180 shape=stick aspect=5 object=0.988x0.198 walls=1 clearance=0.016 gap=0.392 slot=0.258 wall_thickness=0.688 mesh_walls=stl_mm
name: slot_test_005
bounds: [-2.724, -1.145, 2.724, 1.145]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.106, -0.850]
object:
  shape: {box: [0.988, 0.198, 0.200]}
  start: [-1.769, -0.594]
goal: {center: [0.913, -0.018], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.213, 0.100, 0.4]}, pose: [-2.618, 0.355]}
  - {shape: {box: [1.725, 0.100, 0.4]}, pose: [-1.257, 0.355]}
  - {shape: {box: [1.508, 0.100, 0.4]}, pose: [1.048, 0.355]}
  - {shape: {box: [0.530, 0.100, 0.4]}, pose: [2.459, 0.355]}
  - {shape: {mesh: {file: meshes/slot_test_005_wall1.stl, scale: 0.001}}, pose: [-0.050, -0.688]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_005_wall2.stl, scale: 0.001}}, pose: [-0.050, 0.216]}   # STL in mm
