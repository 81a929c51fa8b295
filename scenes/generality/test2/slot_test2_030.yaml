# slot_test2_030: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000030: agent_radius=0.220 shape=stick aspect=2 object=0.545x0.273 walls=4 clearance=0.027 gap=0.494 slot=0.333 wall_thickness=0.245 mesh_walls=stl_mm
name: slot_test2_030
bounds: [-5.470, -1.325, 5.470, 1.325]
robot: robots/disc_agent_r220.urdf
agent_start: [-4.065, 0.141]
object:
  shape: {box: [0.545, 0.273, 0.200]}
  start: [-4.584, 0.203]
goal: {center: [4.405, -0.105], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.783, 0.100, 0.4]}, pose: [-5.079, 0.605]}
  - {shape: {box: [0.673, 0.100, 0.4]}, pose: [-3.856, 0.605]}
  - {shape: {box: [1.493, 0.100, 0.4]}, pose: [-2.528, 0.605]}
  - {shape: {box: [0.233, 0.100, 0.4]}, pose: [-1.171, 0.605]}
  - {shape: {box: [1.081, 0.100, 0.4]}, pose: [-0.269, 0.605]}
  - {shape: {box: [0.385, 0.100, 0.4]}, pose: [0.958, 0.605]}
  - {shape: {box: [0.590, 0.100, 0.4]}, pose: [1.690, 0.605]}
  - {shape: {box: [0.936, 0.100, 0.4]}, pose: [2.947, 0.605]}
  - {shape: {box: [0.641, 0.100, 0.4]}, pose: [3.981, 0.605]}
  - {shape: {box: [0.675, 0.100, 0.4]}, pose: [5.132, 0.605]}
  - {shape: {mesh: {file: meshes/slot_test2_030_wall1.stl, scale: 0.001}}, pose: [-3.397, -1.000]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_030_wall2.stl, scale: 0.001}}, pose: [-3.397, 0.157]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_030_wall3.stl, scale: 0.001}}, pose: [-0.933, -1.113]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_030_wall4.stl, scale: 0.001}}, pose: [-0.933, 0.044]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_030_wall5.stl, scale: 0.001}}, pose: [1.272, -1.064]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_030_wall6.stl, scale: 0.001}}, pose: [1.272, 0.092]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_030_wall7.stl, scale: 0.001}}, pose: [3.538, -1.231]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_030_wall8.stl, scale: 0.001}}, pose: [3.538, -0.075]}   # STL in mm
