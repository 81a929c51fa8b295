# slot_dev_008: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 8: agent_radius=0.250 shape=stick aspect=5 object=1.188x0.238 walls=1 clearance=0.029 gap=0.558 slot=0.298 wall_thickness=0.888 mesh_walls=stl_mm
name: slot_dev_008
bounds: [-3.174, -1.435, 3.174, 1.435]
robot: robots/disc_agent_r250.urdf
agent_start: [-1.004, -1.044]
object:
  shape: {box: [1.188, 0.238, 0.200]}
  start: [-1.327, -0.093]
goal: {center: [1.014, 0.089], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.376, 0.100, 0.4]}, pose: [-2.986, 0.395]}
  - {shape: {box: [1.576, 0.100, 0.4]}, pose: [-1.452, 0.395]}
  - {shape: {box: [0.809, 0.100, 0.4]}, pose: [0.628, 0.395]}
  - {shape: {box: [1.583, 0.100, 0.4]}, pose: [2.382, 0.395]}
  - {shape: {mesh: {file: meshes/slot_dev_008_wall1.stl, scale: 0.001}}, pose: [-0.220, -1.267]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_008_wall2.stl, scale: 0.001}}, pose: [-0.220, -0.178]}   # STL in mm
