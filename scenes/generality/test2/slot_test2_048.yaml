# slot_test2_048: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000048: agent_radius=0.230 shape=stick aspect=2 object=0.697x0.349 walls=4 clearance=0.031 gap=0.522 slot=0.409 wall_thickness=0.397 mesh_walls=stl_mm
name: slot_test2_048
bounds: [-6.164, -1.515, 6.164, 1.515]
robot: robots/disc_agent_r230.urdf
agent_start: [-5.421, -1.090]
object:
  shape: {box: [0.697, 0.349, 0.200]}
  start: [-5.142, 0.227]
goal: {center: [5.255, -1.203], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.122, 0.100, 0.4]}, pose: [-6.103, 0.575]}
  - {shape: {box: [1.386, 0.100, 0.4]}, pose: [-4.827, 0.575]}
  - {shape: {box: [0.343, 0.100, 0.4]}, pose: [-3.566, 0.575]}
  - {shape: {box: [1.095, 0.100, 0.4]}, pose: [-2.325, 0.575]}
  - {shape: {box: [1.174, 0.100, 0.4]}, pose: [-0.793, 0.575]}
  - {shape: {box: [0.714, 0.100, 0.4]}, pose: [0.673, 0.575]}
  - {shape: {box: [0.204, 0.100, 0.4]}, pose: [1.529, 0.575]}
  - {shape: {box: [1.624, 0.100, 0.4]}, pose: [2.965, 0.575]}
  - {shape: {box: [0.489, 0.100, 0.4]}, pose: [4.418, 0.575]}
  - {shape: {box: [0.979, 0.100, 0.4]}, pose: [5.674, 0.575]}
  - {shape: {mesh: {file: meshes/slot_test2_048_wall1.stl, scale: 0.001}}, pose: [-3.936, -1.314]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_048_wall2.stl, scale: 0.001}}, pose: [-3.936, -0.039]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_048_wall3.stl, scale: 0.001}}, pose: [-1.579, -1.108]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_048_wall4.stl, scale: 0.001}}, pose: [-1.579, 0.166]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_048_wall5.stl, scale: 0.001}}, pose: [1.228, -1.078]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_048_wall6.stl, scale: 0.001}}, pose: [1.228, 0.197]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_048_wall7.stl, scale: 0.001}}, pose: [3.976, -1.267]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_048_wall8.stl, scale: 0.001}}, pose: [3.976, 0.008]}   # STL in mm
