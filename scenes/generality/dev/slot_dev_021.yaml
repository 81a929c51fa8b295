# slot_dev_021: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 21: agent_radius=0.100 shape=stick aspect=4 object=0.369x0.092 walls=1 clearance=0.015 gap=0.230 slot=0.152 wall_thickness=0.069 mesh_walls=stl_mm
name: slot_dev_021
bounds: [-1.434, -0.885, 1.434, 0.885]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.303, -0.634]
object:
  shape: {box: [0.369, 0.092, 0.200]}
  start: [-0.585, 0.045]
goal: {center: [1.020, -0.350], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.653, 0.100, 0.4]}, pose: [-1.108, 0.245]}
  - {shape: {box: [0.347, 0.100, 0.4]}, pose: [-0.378, 0.245]}
  - {shape: {box: [1.198, 0.100, 0.4]}, pose: [0.464, 0.245]}
  - {shape: {box: [0.142, 0.100, 0.4]}, pose: [1.364, 0.245]}
  - {shape: {mesh: {file: meshes/slot_dev_021_wall1.stl, scale: 0.001}}, pose: [-0.170, -0.554]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_021_wall2.stl, scale: 0.001}}, pose: [-0.170, 0.112]}   # STL in mm
