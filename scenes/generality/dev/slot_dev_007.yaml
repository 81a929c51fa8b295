# slot_dev_007: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 7: agent_radius=0.250 shape=stick aspect=2 object=0.663x0.332 walls=3 clearance=0.038 gap=0.576 slot=0.392 wall_thickness=0.363 mesh_walls=stl_mm
name: slot_dev_007
bounds: [-4.785, -1.645, 4.785, 1.645]
robot: robots/disc_agent_r250.urdf
agent_start: [-4.300, 0.143]
object:
  shape: {box: [0.663, 0.332, 0.200]}
  start: [-3.389, -1.172]
goal: {center: [3.723, -0.392], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.905, 0.100, 0.4]}, pose: [-4.332, 0.615]}
  - {shape: {box: [0.829, 0.100, 0.4]}, pose: [-2.889, 0.615]}
  - {shape: {box: [0.301, 0.100, 0.4]}, pose: [-1.961, 0.615]}
  - {shape: {box: [1.253, 0.100, 0.4]}, pose: [-0.608, 0.615]}
  - {shape: {box: [1.049, 0.100, 0.4]}, pose: [0.906, 0.615]}
  - {shape: {box: [0.375, 0.100, 0.4]}, pose: [2.194, 0.615]}
  - {shape: {box: [0.622, 0.100, 0.4]}, pose: [3.055, 0.615]}
  - {shape: {box: [0.842, 0.100, 0.4]}, pose: [4.363, 0.615]}
  - {shape: {mesh: {file: meshes/slot_dev_007_wall1.stl, scale: 0.001}}, pose: [-2.293, -1.402]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_007_wall2.stl, scale: 0.001}}, pose: [-2.293, -0.051]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_007_wall3.stl, scale: 0.001}}, pose: [0.200, -1.495]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_007_wall4.stl, scale: 0.001}}, pose: [0.200, -0.144]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_007_wall5.stl, scale: 0.001}}, pose: [2.563, -0.828]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_007_wall6.stl, scale: 0.001}}, pose: [2.563, 0.523]}   # STL in mm
