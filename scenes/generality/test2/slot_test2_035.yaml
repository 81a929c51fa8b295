# slot_test2_035: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000035: agent_radius=0.210 shape=stick aspect=3 object=0.647x0.216 walls=2 clearance=0.041 gap=0.502 slot=0.276 wall_thickness=0.347 mesh_walls=stl_mm
name: slot_test2_035
bounds: [-3.332, -1.380, 3.332, 1.380]
robot: robots/disc_agent_r210.urdf
agent_start: [-2.573, -1.096]
object:
  shape: {box: [0.647, 0.216, 0.200]}
  start: [-1.849, -1.210]
goal: {center: [2.539, -1.078], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.283, 0.100, 0.4]}, pose: [-2.691, 0.680]}
  - {shape: {box: [0.095, 0.100, 0.4]}, pose: [-1.500, 0.680]}
  - {shape: {box: [0.178, 0.100, 0.4]}, pose: [-1.016, 0.680]}
  - {shape: {box: [1.210, 0.100, 0.4]}, pose: [0.180, 0.680]}
  - {shape: {box: [1.051, 0.100, 0.4]}, pose: [1.657, 0.680]}
  - {shape: {box: [0.647, 0.100, 0.4]}, pose: [3.009, 0.680]}
  - {shape: {mesh: {file: meshes/slot_test2_035_wall1.stl, scale: 0.001}}, pose: [-1.279, -0.848]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_035_wall2.stl, scale: 0.001}}, pose: [-1.279, 0.345]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_035_wall3.stl, scale: 0.001}}, pose: [0.958, -1.272]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_035_wall4.stl, scale: 0.001}}, pose: [0.958, -0.079]}   # STL in mm
