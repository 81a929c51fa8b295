# slot_dev_003: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 3: agent_radius=0.230 shape=stick aspect=3 object=0.825x0.275 walls=1 clearance=0.030 gap=0.520 slot=0.335 wall_thickness=0.525 mesh_walls=stl_mm
name: slot_dev_003
bounds: [-2.527, -1.405, 2.527, 1.405]
robot: robots/disc_agent_r230.urdf
agent_start: [-1.542, 0.234]
object:
  shape: {box: [0.825, 0.275, 0.200]}
  start: [-1.260, -0.934]
goal: {center: [1.244, -0.616], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.281, 0.100, 0.4]}, pose: [-2.387, 0.685]}
  - {shape: {box: [1.349, 0.100, 0.4]}, pose: [-1.052, 0.685]}
  - {shape: {box: [0.783, 0.100, 0.4]}, pose: [0.539, 0.685]}
  - {shape: {box: [1.077, 0.100, 0.4]}, pose: [1.989, 0.685]}
  - {shape: {mesh: {file: meshes/slot_dev_003_wall1.stl, scale: 0.001}}, pose: [-0.115, -0.784]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_003_wall2.stl, scale: 0.001}}, pose: [-0.115, 0.453]}   # STL in mm
