# slot_test_018: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000018: agent_radius=0.120 shape=stick aspect=5 object=0.413x0.083 walls=1 clearance=0.029 gap=0.298 slot=0.143 wall_thickness=0.113 mesh_walls=stl_mm
name: slot_test_018
bounds: [-1.661, -0.900, 1.661, 0.900]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.765, -0.020]
object:
  shape: {box: [0.413, 0.083, 0.200]}
  start: [-0.526, -0.740]
goal: {center: [1.213, -0.192], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.507, 0.100, 0.4]}, pose: [-1.408, 0.190]}
  - {shape: {box: [0.775, 0.100, 0.4]}, pose: [-0.469, 0.190]}
  - {shape: {box: [0.517, 0.100, 0.4]}, pose: [0.290, 0.190]}
  - {shape: {box: [0.815, 0.100, 0.4]}, pose: [1.254, 0.190]}
  - {shape: {mesh: {file: meshes/slot_test_018_wall1.stl, scale: 0.001}}, pose: [-0.025, -0.630]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_018_wall2.stl, scale: 0.001}}, pose: [-0.025, 0.011]}   # STL in mm
