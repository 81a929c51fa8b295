# slot_dev_017: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 17: agent_radius=0.240 shape=stick aspect=2 object=0.680x0.340 walls=1 clearance=0.013 gap=0.506 slot=0.400 wall_thickness=0.380 mesh_walls=stl_mm
name: slot_dev_017
bounds: [-2.255, -1.530, 2.255, 1.530]
robot: robots/disc_agent_r240.urdf
agent_start: [-1.585, -1.057]
object:
  shape: {box: [0.680, 0.340, 0.200]}
  start: [-0.912, -0.781]
goal: {center: [1.584, -0.339], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.345, 0.100, 0.4]}, pose: [-2.083, 0.520]}
  - {shape: {box: [1.159, 0.100, 0.4]}, pose: [-0.825, 0.520]}
  - {shape: {box: [1.099, 0.100, 0.4]}, pose: [0.684, 0.520]}
  - {shape: {box: [0.515, 0.100, 0.4]}, pose: [1.997, 0.520]}
  - {shape: {mesh: {file: meshes/slot_dev_017_wall1.stl, scale: 0.001}}, pose: [-0.055, -1.004]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_017_wall2.stl, scale: 0.001}}, pose: [-0.055, 0.246]}   # STL in mm
