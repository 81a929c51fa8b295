# slot_test2_004: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000004: agent_radius=0.110 shape=stick aspect=4 object=0.377x0.094 walls=4 clearance=0.038 gap=0.296 slot=0.154 wall_thickness=0.077 mesh_walls=stl_mm
name: slot_test2_004
bounds: [-3.534, -0.890, 3.534, 0.890]
robot: robots/disc_agent_r110.urdf
agent_start: [-2.648, 0.014]
object:
  shape: {box: [0.377, 0.094, 0.200]}
  start: [-2.852, -0.665]
goal: {center: [3.089, -0.130], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.338, 0.100, 0.4]}, pose: [-3.365, 0.210]}
  - {shape: {box: [0.866, 0.100, 0.4]}, pose: [-2.467, 0.210]}
  - {shape: {box: [0.399, 0.100, 0.4]}, pose: [-1.757, 0.210]}
  - {shape: {box: [0.825, 0.100, 0.4]}, pose: [-0.849, 0.210]}
  - {shape: {box: [0.286, 0.100, 0.4]}, pose: [-0.217, 0.210]}
  - {shape: {box: [0.808, 0.100, 0.4]}, pose: [0.626, 0.210]}
  - {shape: {box: [0.091, 0.100, 0.4]}, pose: [1.153, 0.210]}
  - {shape: {box: [0.833, 0.100, 0.4]}, pose: [1.910, 0.210]}
  - {shape: {box: [0.051, 0.100, 0.4]}, pose: [2.429, 0.210]}
  - {shape: {box: [0.783, 0.100, 0.4]}, pose: [3.143, 0.210]}
  - {shape: {mesh: {file: meshes/slot_test2_004_wall1.stl, scale: 0.001}}, pose: [-1.995, -0.672]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_004_wall2.stl, scale: 0.001}}, pose: [-1.995, -0.020]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_004_wall3.stl, scale: 0.001}}, pose: [-0.398, -0.817]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_004_wall4.stl, scale: 0.001}}, pose: [-0.398, -0.165]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_004_wall5.stl, scale: 0.001}}, pose: [1.069, -0.811]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_004_wall6.stl, scale: 0.001}}, pose: [1.069, -0.159]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_004_wall7.stl, scale: 0.001}}, pose: [2.365, -0.805]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_004_wall8.stl, scale: 0.001}}, pose: [2.365, -0.153]}   # STL in mm
