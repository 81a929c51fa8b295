# slot_test_014: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000014: agent_radius=0.220 shape=stick aspect=2 object=0.552x0.276 walls=4 clearance=0.011 gap=0.462 slot=0.336 wall_thickness=0.252 mesh_walls=stl_mm
name: slot_test_014
bounds: [-5.419, -1.425, 5.419, 1.425]
robot: robots/disc_agent_r220.urdf
agent_start: [-4.830, -0.375]
object:
  shape: {box: [0.552, 0.276, 0.200]}
  start: [-4.338, -0.083]
goal: {center: [4.270, -1.109], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.190, 0.100, 0.4]}, pose: [-5.324, 0.495]}
  - {shape: {box: [1.238, 0.100, 0.4]}, pose: [-4.148, 0.495]}
  - {shape: {box: [0.614, 0.100, 0.4]}, pose: [-2.970, 0.495]}
  - {shape: {box: [0.844, 0.100, 0.4]}, pose: [-1.779, 0.495]}
  - {shape: {box: [0.752, 0.100, 0.4]}, pose: [-0.729, 0.495]}
  - {shape: {box: [0.676, 0.100, 0.4]}, pose: [0.447, 0.495]}
  - {shape: {box: [1.650, 0.100, 0.4]}, pose: [1.862, 0.495]}
  - {shape: {box: [0.078, 0.100, 0.4]}, pose: [3.188, 0.495]}
  - {shape: {box: [0.862, 0.100, 0.4]}, pose: [3.910, 0.495]}
  - {shape: {box: [0.616, 0.100, 0.4]}, pose: [5.111, 0.495]}
  - {shape: {mesh: {file: meshes/slot_test_014_wall1.stl, scale: 0.001}}, pose: [-3.403, -1.333]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_014_wall2.stl, scale: 0.001}}, pose: [-3.403, -0.179]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_014_wall3.stl, scale: 0.001}}, pose: [-1.231, -1.342]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_014_wall4.stl, scale: 0.001}}, pose: [-1.231, -0.189]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_014_wall5.stl, scale: 0.001}}, pose: [0.911, -0.816]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_014_wall6.stl, scale: 0.001}}, pose: [0.911, 0.338]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_014_wall7.stl, scale: 0.001}}, pose: [3.353, -1.089]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_014_wall8.stl, scale: 0.001}}, pose: [3.353, 0.064]}   # STL in mm
