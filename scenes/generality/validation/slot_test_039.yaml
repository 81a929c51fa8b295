# slot_test_039: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000039: agent_radius=0.100 shape=stick aspect=5 object=0.352x0.070 walls=2 clearance=0.030 gap=0.260 slot=0.130 wall_thickness=0.052 mesh_walls=stl_mm
name: slot_test_039
bounds: [-2.002, -1.070, 2.002, 1.070]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.675, -0.001]
object:
  shape: {box: [0.352, 0.070, 0.200]}
  start: [-1.498, -0.573]
goal: {center: [1.721, -0.858], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.222, 0.100, 0.4]}, pose: [-1.891, 0.410]}
  - {shape: {box: [1.008, 0.100, 0.4]}, pose: [-1.016, 0.410]}
  - {shape: {box: [0.131, 0.100, 0.4]}, pose: [-0.394, 0.410]}
  - {shape: {box: [0.779, 0.100, 0.4]}, pose: [0.321, 0.410]}
  - {shape: {box: [0.741, 0.100, 0.4]}, pose: [1.133, 0.410]}
  - {shape: {box: [0.239, 0.100, 0.4]}, pose: [1.882, 0.410]}
  - {shape: {mesh: {file: meshes/slot_test_039_wall1.stl, scale: 0.001}}, pose: [-0.486, -0.602]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_039_wall2.stl, scale: 0.001}}, pose: [-0.486, 0.228]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_039_wall3.stl, scale: 0.001}}, pose: [0.736, -0.926]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_039_wall4.stl, scale: 0.001}}, pose: [0.736, -0.096]}   # STL in mm
