# slot_test2_047: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000047: agent_radius=0.190 shape=stick aspect=4 object=0.752x0.188 walls=4 clearance=0.040 gap=0.460 slot=0.248 wall_thickness=0.452 mesh_walls=stl_mm
name: slot_test2_047
bounds: [-5.924, -1.245, 5.924, 1.245]
robot: robots/disc_agent_r190.urdf
agent_start: [-4.783, -0.546]
object:
  shape: {box: [0.752, 0.188, 0.200]}
  start: [-4.572, -0.084]
goal: {center: [4.800, -0.647], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.687, 0.100, 0.4]}, pose: [-5.580, 0.445]}
  - {shape: {box: [0.913, 0.100, 0.4]}, pose: [-4.320, 0.445]}
  - {shape: {box: [1.068, 0.100, 0.4]}, pose: [-2.878, 0.445]}
  - {shape: {box: [0.582, 0.100, 0.4]}, pose: [-1.593, 0.445]}
  - {shape: {box: [0.982, 0.100, 0.4]}, pose: [-0.359, 0.445]}
  - {shape: {box: [0.568, 0.100, 0.4]}, pose: [0.876, 0.445]}
  - {shape: {box: [0.388, 0.100, 0.4]}, pose: [1.806, 0.445]}
  - {shape: {box: [1.132, 0.100, 0.4]}, pose: [3.026, 0.445]}
  - {shape: {box: [0.476, 0.100, 0.4]}, pose: [4.282, 0.445]}
  - {shape: {box: [0.944, 0.100, 0.4]}, pose: [5.452, 0.445]}
  - {shape: {mesh: {file: meshes/slot_test2_047_wall1.stl, scale: 0.001}}, pose: [-3.638, -1.073]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_047_wall2.stl, scale: 0.001}}, pose: [-3.638, -0.079]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_047_wall3.stl, scale: 0.001}}, pose: [-1.076, -0.889]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_047_wall4.stl, scale: 0.001}}, pose: [-1.076, 0.105]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_047_wall5.stl, scale: 0.001}}, pose: [1.386, -0.663]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_047_wall6.stl, scale: 0.001}}, pose: [1.386, 0.331]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_047_wall7.stl, scale: 0.001}}, pose: [3.818, -1.067]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_047_wall8.stl, scale: 0.001}}, pose: [3.818, -0.073]}   # STL in mm
