# slot_test_023: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000023: agent_radius=0.220 shape=stick aspect=4 object=0.672x0.168 walls=1 clearance=0.041 gap=0.522 slot=0.228 wall_thickness=0.372 mesh_walls=stl_mm
name: slot_test_023
bounds: [-2.311, -1.345, 2.311, 1.345]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.436, 0.192]
object:
  shape: {box: [0.672, 0.168, 0.200]}
  start: [-0.768, -0.203]
goal: {center: [1.610, -0.609], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.151, 0.100, 0.4]}, pose: [-1.736, 0.635]}
  - {shape: {box: [0.377, 0.100, 0.4]}, pose: [-0.450, 0.635]}
  - {shape: {box: [0.107, 0.100, 0.4]}, pose: [0.164, 0.635]}
  - {shape: {box: [1.571, 0.100, 0.4]}, pose: [1.526, 0.635]}
  - {shape: {mesh: {file: meshes/slot_test_023_wall1.stl, scale: 0.001}}, pose: [-0.075, -1.236]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_023_wall2.stl, scale: 0.001}}, pose: [-0.075, -0.107]}   # STL in mm
