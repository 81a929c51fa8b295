# slot_test2_015: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000015: agent_radius=0.250 shape=stick aspect=4 object=1.181x0.295 walls=3 clearance=0.037 gap=0.574 slot=0.355 wall_thickness=0.881 mesh_walls=stl_mm
name: slot_test2_015
bounds: [-6.692, -1.545, 6.692, 1.545]
robot: robots/disc_agent_r250.urdf
agent_start: [-4.470, -1.117]
object:
  shape: {box: [1.181, 0.295, 0.200]}
  start: [-5.467, -0.492]
goal: {center: [4.998, -0.680], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.388, 0.100, 0.4]}, pose: [-5.998, 0.625]}
  - {shape: {box: [0.628, 0.100, 0.4]}, pose: [-4.416, 0.625]}
  - {shape: {box: [0.432, 0.100, 0.4]}, pose: [-3.005, 0.625]}
  - {shape: {box: [1.644, 0.100, 0.4]}, pose: [-1.393, 0.625]}
  - {shape: {box: [1.633, 0.100, 0.4]}, pose: [1.127, 0.625]}
  - {shape: {box: [0.743, 0.100, 0.4]}, pose: [2.889, 0.625]}
  - {shape: {box: [0.518, 0.100, 0.4]}, pose: [4.401, 0.625]}
  - {shape: {box: [1.458, 0.100, 0.4]}, pose: [5.963, 0.625]}
  - {shape: {mesh: {file: meshes/slot_test2_015_wall1.stl, scale: 0.001}}, pose: [-3.661, -0.907]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_015_wall2.stl, scale: 0.001}}, pose: [-3.661, 0.381]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_015_wall3.stl, scale: 0.001}}, pose: [-0.130, -1.109]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_015_wall4.stl, scale: 0.001}}, pose: [-0.130, 0.178]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_015_wall5.stl, scale: 0.001}}, pose: [3.701, -1.432]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_015_wall6.stl, scale: 0.001}}, pose: [3.701, -0.145]}   # STL in mm
