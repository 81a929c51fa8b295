# slot_test2_024: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000024: agent_radius=0.240 shape=stick aspect=4 object=0.855x0.214 walls=3 clearance=0.044 gap=0.568 slot=0.274 wall_thickness=0.555 mesh_walls=stl_mm
name: slot_test2_024
bounds: [-5.487, -1.375, 5.487, 1.375]
robot: robots/disc_agent_r240.urdf
agent_start: [-3.541, -0.003]
object:
  shape: {box: [0.855, 0.214, 0.200]}
  start: [-4.244, -0.899]
goal: {center: [4.365, -0.408], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.172, 0.100, 0.4]}, pose: [-5.401, 0.585]}
  - {shape: {box: [1.610, 0.100, 0.4]}, pose: [-3.942, 0.585]}
  - {shape: {box: [0.627, 0.100, 0.4]}, pose: [-2.269, 0.585]}
  - {shape: {box: [1.115, 0.100, 0.4]}, pose: [-0.830, 0.585]}
  - {shape: {box: [1.340, 0.100, 0.4]}, pose: [0.953, 0.585]}
  - {shape: {box: [0.452, 0.100, 0.4]}, pose: [2.417, 0.585]}
  - {shape: {box: [0.851, 0.100, 0.4]}, pose: [3.623, 0.585]}
  - {shape: {box: [0.871, 0.100, 0.4]}, pose: [5.052, 0.585]}
  - {shape: {mesh: {file: meshes/slot_test2_024_wall1.stl, scale: 0.001}}, pose: [-2.860, -1.145]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_024_wall2.stl, scale: 0.001}}, pose: [-2.860, -0.003]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_024_wall3.stl, scale: 0.001}}, pose: [0.005, -1.026]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_024_wall4.stl, scale: 0.001}}, pose: [0.005, 0.115]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_024_wall5.stl, scale: 0.001}}, pose: [2.920, -1.086]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_024_wall6.stl, scale: 0.001}}, pose: [2.920, 0.056]}   # STL in mm
