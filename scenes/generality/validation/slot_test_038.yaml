# slot_test_038: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000038: agent_radius=0.150 shape=stick aspect=4 object=0.788x0.197 walls=4 clearance=0.029 gap=0.358 slot=0.257 wall_thickness=0.488 mesh_walls=stl_mm
name: slot_test_038
bounds: [-5.796, -1.285, 5.796, 1.285]
robot: robots/disc_agent_r150.urdf
agent_start: [-5.447, -0.377]
object:
  shape: {box: [0.788, 0.197, 0.200]}
  start: [-4.341, -1.111]
goal: {center: [4.654, -1.019], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.370, 0.100, 0.4]}, pose: [-5.611, 0.525]}
  - {shape: {box: [1.252, 0.100, 0.4]}, pose: [-4.442, 0.525]}
  - {shape: {box: [1.056, 0.100, 0.4]}, pose: [-2.800, 0.525]}
  - {shape: {box: [0.556, 0.100, 0.4]}, pose: [-1.636, 0.525]}
  - {shape: {box: [1.536, 0.100, 0.4]}, pose: [-0.102, 0.525]}
  - {shape: {box: [0.176, 0.100, 0.4]}, pose: [1.112, 0.525]}
  - {shape: {box: [1.049, 0.100, 0.4]}, pose: [2.212, 0.525]}
  - {shape: {box: [0.393, 0.100, 0.4]}, pose: [3.292, 0.525]}
  - {shape: {box: [1.249, 0.100, 0.4]}, pose: [4.600, 0.525]}
  - {shape: {box: [0.213, 0.100, 0.4]}, pose: [5.690, 0.525]}
  - {shape: {mesh: {file: meshes/slot_test_038_wall1.stl, scale: 0.001}}, pose: [-3.572, -1.071]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_038_wall2.stl, scale: 0.001}}, pose: [-3.572, -0.012]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_038_wall3.stl, scale: 0.001}}, pose: [-1.114, -0.932]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_038_wall4.stl, scale: 0.001}}, pose: [-1.114, 0.126]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_038_wall5.stl, scale: 0.001}}, pose: [1.444, -1.143]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_038_wall6.stl, scale: 0.001}}, pose: [1.444, -0.084]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_038_wall7.stl, scale: 0.001}}, pose: [3.732, -0.609]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_038_wall8.stl, scale: 0.001}}, pose: [3.732, 0.450]}   # STL in mm
