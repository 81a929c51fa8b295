# slot_test_049: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000049: agent_radius=0.150 shape=stick aspect=4 object=0.469x0.117 walls=2 clearance=0.033 gap=0.366 slot=0.177 wall_thickness=0.169 mesh_walls=stl_mm
name: slot_test_049
bounds: [-2.454, -1.065, 2.454, 1.065]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.969, -0.141]
object:
  shape: {box: [0.469, 0.117, 0.200]}
  start: [-1.417, 0.046]
goal: {center: [1.336, -0.242], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.745, 0.100, 0.4]}, pose: [-2.081, 0.375]}
  - {shape: {box: [0.339, 0.100, 0.4]}, pose: [-1.173, 0.375]}
  - {shape: {box: [0.839, 0.100, 0.4]}, pose: [-0.415, 0.375]}
  - {shape: {box: [0.425, 0.100, 0.4]}, pose: [0.583, 0.375]}
  - {shape: {box: [0.325, 0.100, 0.4]}, pose: [1.127, 0.375]}
  - {shape: {box: [0.799, 0.100, 0.4]}, pose: [2.054, 0.375]}
  - {shape: {mesh: {file: meshes/slot_test_049_wall1.stl, scale: 0.001}}, pose: [-0.919, -0.927]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_049_wall2.stl, scale: 0.001}}, pose: [-0.919, -0.094]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_049_wall3.stl, scale: 0.001}}, pose: [0.880, -0.671]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_049_wall4.stl, scale: 0.001}}, pose: [0.880, 0.163]}   # STL in mm
