# slot_dev_011: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 11: agent_radius=0.190 shape=stick aspect=3 object=0.701x0.234 walls=2 clearance=0.023 gap=0.426 slot=0.294 wall_thickness=0.401 mesh_walls=stl_mm
name: slot_dev_011
bounds: [-3.486, -1.270, 3.486, 1.270]
robot: robots/disc_agent_r190.urdf
agent_start: [-3.125, -0.431]
object:
  shape: {box: [0.701, 0.234, 0.200]}
  start: [-2.170, -0.621]
goal: {center: [2.622, -0.117], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.857, 0.100, 0.4]}, pose: [-3.057, 0.360]}
  - {shape: {box: [0.847, 0.100, 0.4]}, pose: [-1.779, 0.360]}
  - {shape: {box: [1.170, 0.100, 0.4]}, pose: [-0.370, 0.360]}
  - {shape: {box: [0.644, 0.100, 0.4]}, pose: [0.963, 0.360]}
  - {shape: {box: [0.933, 0.100, 0.4]}, pose: [2.153, 0.360]}
  - {shape: {box: [0.441, 0.100, 0.4]}, pose: [3.266, 0.360]}
  - {shape: {mesh: {file: meshes/slot_dev_011_wall1.stl, scale: 0.001}}, pose: [-1.155, -1.185]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_011_wall2.stl, scale: 0.001}}, pose: [-1.155, -0.198]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_011_wall3.stl, scale: 0.001}}, pose: [1.486, -1.175]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_011_wall4.stl, scale: 0.001}}, pose: [1.486, -0.188]}   # STL in mm
