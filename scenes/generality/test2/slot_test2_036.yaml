# slot_test2_036: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000036: agent_radius=0.230 shape=stick aspect=3 object=0.746x0.249 walls=2 clearance=0.039 gap=0.538 slot=0.309 wall_thickness=0.446 mesh_walls=stl_mm
name: slot_test2_036
bounds: [-3.676, -1.310, 3.676, 1.310]
robot: robots/disc_agent_r230.urdf
agent_start: [-1.924, 0.171]
object:
  shape: {box: [0.746, 0.249, 0.200]}
  start: [-2.617, -0.970]
goal: {center: [2.557, -1.069], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.730, 0.100, 0.4]}, pose: [-3.311, 0.550]}
  - {shape: {box: [0.812, 0.100, 0.4]}, pose: [-2.002, 0.550]}
  - {shape: {box: [1.082, 0.100, 0.4]}, pose: [-0.609, 0.550]}
  - {shape: {box: [0.710, 0.100, 0.4]}, pose: [0.825, 0.550]}
  - {shape: {box: [0.718, 0.100, 0.4]}, pose: [1.985, 0.550]}
  - {shape: {box: [0.794, 0.100, 0.4]}, pose: [3.279, 0.550]}
  - {shape: {mesh: {file: meshes/slot_test2_036_wall1.stl, scale: 0.001}}, pose: [-1.373, -1.176]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_036_wall2.stl, scale: 0.001}}, pose: [-1.373, -0.067]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_036_wall3.stl, scale: 0.001}}, pose: [1.403, -0.991]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_036_wall4.stl, scale: 0.001}}, pose: [1.403, 0.118]}   # STL in mm
