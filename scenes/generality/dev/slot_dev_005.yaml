# slot_dev_005: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 5: agent_radius=0.100 shape=stick aspect=5 object=0.362x0.072 walls=4 clearance=0.049 gap=0.298 slot=0.132 wall_thickness=0.062 mesh_walls=stl_mm
name: slot_dev_005
bounds: [-3.454, -0.895, 3.454, 0.895]
robot: robots/disc_agent_r100.urdf
agent_start: [-2.825, -0.610]
object:
  shape: {box: [0.362, 0.072, 0.200]}
  start: [-2.702, -0.363]
goal: {center: [3.152, -0.389], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.355, 0.100, 0.4]}, pose: [-3.277, 0.275]}
  - {shape: {box: [0.497, 0.100, 0.4]}, pose: [-2.553, 0.275]}
  - {shape: {box: [0.837, 0.100, 0.4]}, pose: [-1.824, 0.275]}
  - {shape: {box: [0.275, 0.100, 0.4]}, pose: [-0.970, 0.275]}
  - {shape: {box: [0.102, 0.100, 0.4]}, pose: [-0.719, 0.275]}
  - {shape: {box: [1.000, 0.100, 0.4]}, pose: [0.130, 0.275]}
  - {shape: {box: [0.453, 0.100, 0.4]}, pose: [0.919, 0.275]}
  - {shape: {box: [0.619, 0.100, 0.4]}, pose: [1.752, 0.275]}
  - {shape: {box: [0.524, 0.100, 0.4]}, pose: [2.386, 0.275]}
  - {shape: {box: [0.508, 0.100, 0.4]}, pose: [3.200, 0.275]}
  - {shape: {mesh: {file: meshes/slot_dev_005_wall1.stl, scale: 0.001}}, pose: [-2.273, -0.512]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_005_wall2.stl, scale: 0.001}}, pose: [-2.273, 0.164]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_005_wall3.stl, scale: 0.001}}, pose: [-0.801, -0.823]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_005_wall4.stl, scale: 0.001}}, pose: [-0.801, -0.147]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_005_wall5.stl, scale: 0.001}}, pose: [0.661, -0.822]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_005_wall6.stl, scale: 0.001}}, pose: [0.661, -0.145]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_005_wall7.stl, scale: 0.001}}, pose: [2.093, -0.789]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_005_wall8.stl, scale: 0.001}}, pose: [2.093, -0.113]}   # STL in mm
