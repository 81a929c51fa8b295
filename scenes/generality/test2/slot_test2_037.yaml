# slot_test2_037: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000037: agent_radius=0.230 shape=stick aspect=5 object=1.058x0.212 walls=4 clearance=0.036 gap=0.532 slot=0.272 wall_thickness=0.758 mesh_walls=stl_mm
name: slot_test2_037
bounds: [-7.686, -1.430, 7.686, 1.430]
robot: robots/disc_agent_r230.urdf
agent_start: [-7.258, -1.004]
object:
  shape: {box: [1.058, 0.212, 0.200]}
  start: [-6.252, -0.603]
goal: {center: [6.260, -0.335], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.311, 0.100, 0.4]}, pose: [-7.530, 0.680]}
  - {shape: {box: [1.877, 0.100, 0.4]}, pose: [-5.904, 0.680]}
  - {shape: {box: [0.416, 0.100, 0.4]}, pose: [-4.000, 0.680]}
  - {shape: {box: [1.402, 0.100, 0.4]}, pose: [-2.559, 0.680]}
  - {shape: {box: [0.232, 0.100, 0.4]}, pose: [-0.984, 0.680]}
  - {shape: {box: [1.756, 0.100, 0.4]}, pose: [0.542, 0.680]}
  - {shape: {box: [1.604, 0.100, 0.4]}, pose: [2.980, 0.680]}
  - {shape: {box: [0.254, 0.100, 0.4]}, pose: [4.441, 0.680]}
  - {shape: {box: [0.698, 0.100, 0.4]}, pose: [5.675, 0.680]}
  - {shape: {box: [1.130, 0.100, 0.4]}, pose: [7.121, 0.680]}
  - {shape: {mesh: {file: meshes/slot_test2_037_wall1.stl, scale: 0.001}}, pose: [-4.587, -0.866]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_037_wall2.stl, scale: 0.001}}, pose: [-4.587, 0.350]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_037_wall3.stl, scale: 0.001}}, pose: [-1.479, -0.919]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_037_wall4.stl, scale: 0.001}}, pose: [-1.479, 0.297]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_037_wall5.stl, scale: 0.001}}, pose: [1.799, -0.752]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_037_wall6.stl, scale: 0.001}}, pose: [1.799, 0.464]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_037_wall7.stl, scale: 0.001}}, pose: [4.947, -0.640]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_037_wall8.stl, scale: 0.001}}, pose: [4.947, 0.576]}   # STL in mm
