# slot_test2_018: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000018: agent_radius=0.230 shape=stick aspect=4 object=0.959x0.240 walls=1 clearance=0.034 gap=0.528 slot=0.300 wall_thickness=0.659 mesh_walls=stl_mm
name: slot_test2_018
bounds: [-2.684, -1.450, 2.684, 1.450]
robot: robots/disc_agent_r230.urdf
agent_start: [-1.163, 0.079]
object:
  shape: {box: [0.959, 0.240, 0.200]}
  start: [-1.439, -0.599]
goal: {center: [2.054, -0.288], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.401, 0.100, 0.4]}, pose: [-1.984, 0.450]}
  - {shape: {box: [0.401, 0.100, 0.4]}, pose: [-0.555, 0.450]}
  - {shape: {box: [0.811, 0.100, 0.4]}, pose: [0.710, 0.450]}
  - {shape: {box: [1.041, 0.100, 0.4]}, pose: [2.164, 0.450]}
  - {shape: {mesh: {file: meshes/slot_test2_018_wall1.stl, scale: 0.001}}, pose: [-0.025, -1.031]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_018_wall2.stl, scale: 0.001}}, pose: [-0.025, 0.094]}   # STL in mm
