# slot_test2_046: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000046: agent_radius=0.110 shape=stick aspect=4 object=0.394x0.099 walls=4 clearance=0.042 gap=0.304 slot=0.159 wall_thickness=0.094 mesh_walls=stl_mm
name: slot_test2_046
bounds: [-3.723, -0.995, 3.723, 0.995]
robot: robots/disc_agent_r110.urdf
agent_start: [-2.646, -0.239]
object:
  shape: {box: [0.394, 0.099, 0.200]}
  start: [-3.173, -0.678]
goal: {center: [3.167, -0.616], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.087, 0.100, 0.4]}, pose: [-3.680, 0.335]}
  - {shape: {box: [0.839, 0.100, 0.4]}, pose: [-2.913, 0.335]}
  - {shape: {box: [0.525, 0.100, 0.4]}, pose: [-2.137, 0.335]}
  - {shape: {box: [0.571, 0.100, 0.4]}, pose: [-1.284, 0.335]}
  - {shape: {box: [0.828, 0.100, 0.4]}, pose: [-0.491, 0.335]}
  - {shape: {box: [0.478, 0.100, 0.4]}, pose: [0.466, 0.335]}
  - {shape: {box: [0.248, 0.100, 0.4]}, pose: [0.923, 0.335]}
  - {shape: {box: [0.828, 0.100, 0.4]}, pose: [1.765, 0.335]}
  - {shape: {box: [1.034, 0.100, 0.4]}, pose: [2.790, 0.335]}
  - {shape: {box: [0.112, 0.100, 0.4]}, pose: [3.667, 0.335]}
  - {shape: {mesh: {file: meshes/slot_test2_046_wall1.stl, scale: 0.001}}, pose: [-2.446, -0.638]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_046_wall2.stl, scale: 0.001}}, pose: [-2.446, 0.132]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_046_wall3.stl, scale: 0.001}}, pose: [-0.952, -0.796]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_046_wall4.stl, scale: 0.001}}, pose: [-0.952, -0.027]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_046_wall5.stl, scale: 0.001}}, pose: [0.752, -0.705]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_046_wall6.stl, scale: 0.001}}, pose: [0.752, 0.064]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_046_wall7.stl, scale: 0.001}}, pose: [2.226, -0.651]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_046_wall8.stl, scale: 0.001}}, pose: [2.226, 0.119]}   # STL in mm
