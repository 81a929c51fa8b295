# slot_test_002: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000002: agent_radius=0.230 shape=stick aspect=3 object=1.074x0.358 walls=1 clearance=0.018 gap=0.496 slot=0.418 wall_thickness=0.774 mesh_walls=stl_mm
name: slot_test_002
bounds: [-2.932, -1.625, 2.932, 1.625]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.456, -0.140]
object:
  shape: {box: [1.074, 0.358, 0.200]}
  start: [-1.866, -0.595]
goal: {center: [2.089, -0.845], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.691, 0.100, 0.4]}, pose: [-2.087, 0.625]}
  - {shape: {box: [0.563, 0.100, 0.4]}, pose: [-0.463, 0.625]}
  - {shape: {box: [0.787, 0.100, 0.4]}, pose: [0.986, 0.625]}
  - {shape: {box: [1.057, 0.100, 0.4]}, pose: [2.403, 0.625]}
  - {shape: {mesh: {file: meshes/slot_test_002_wall1.stl, scale: 0.001}}, pose: [0.205, -1.000]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_002_wall2.stl, scale: 0.001}}, pose: [0.205, 0.359]}   # STL in mm
