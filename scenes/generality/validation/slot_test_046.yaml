# slot_test_046: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000046: agent_radius=0.200 shape=stick aspect=2 object=0.542x0.271 walls=1 clearance=0.038 gap=0.476 slot=0.331 wall_thickness=0.242 mesh_walls=stl_mm
name: slot_test_046
bounds: [-2.001, -1.325, 2.001, 1.325]
robot: robots/disc_agent_r200.urdf
agent_start: [-0.813, -0.014]
object:
  shape: {box: [0.542, 0.271, 0.200]}
  start: [-0.926, -0.870]
goal: {center: [1.086, 0.120], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.196, 0.100, 0.4]}, pose: [-1.403, 0.645]}
  - {shape: {box: [0.158, 0.100, 0.4]}, pose: [-0.250, 0.645]}
  - {shape: {box: [0.089, 0.100, 0.4]}, pose: [0.116, 0.645]}
  - {shape: {box: [1.365, 0.100, 0.4]}, pose: [1.318, 0.645]}
  - {shape: {mesh: {file: meshes/slot_test_046_wall1.stl, scale: 0.001}}, pose: [-0.050, -1.221]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_046_wall2.stl, scale: 0.001}}, pose: [-0.050, -0.045]}   # STL in mm
