# slot_test2_026: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000026: agent_radius=0.110 shape=stick aspect=4 object=0.447x0.112 walls=2 clearance=0.040 gap=0.300 slot=0.172 wall_thickness=0.147 mesh_walls=stl_mm
name: slot_test2_026
bounds: [-2.407, -0.950, 2.407, 0.950]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.713, -0.647]
object:
  shape: {box: [0.447, 0.112, 0.200]}
  start: [-1.326, -0.375]
goal: {center: [1.245, -0.581], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.923, 0.100, 0.4]}, pose: [-1.946, 0.360]}
  - {shape: {box: [0.397, 0.100, 0.4]}, pose: [-0.986, 0.360]}
  - {shape: {box: [0.481, 0.100, 0.4]}, pose: [-0.399, 0.360]}
  - {shape: {box: [0.659, 0.100, 0.4]}, pose: [0.470, 0.360]}
  - {shape: {box: [0.898, 0.100, 0.4]}, pose: [1.396, 0.360]}
  - {shape: {box: [0.262, 0.100, 0.4]}, pose: [2.276, 0.360]}
  - {shape: {mesh: {file: meshes/slot_test2_026_wall1.stl, scale: 0.001}}, pose: [-0.713, -0.725]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_026_wall2.stl, scale: 0.001}}, pose: [-0.713, 0.041]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_026_wall3.stl, scale: 0.001}}, pose: [0.873, -0.502]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_026_wall4.stl, scale: 0.001}}, pose: [0.873, 0.265]}   # STL in mm
