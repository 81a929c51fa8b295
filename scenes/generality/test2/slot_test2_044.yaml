# slot_test2_044: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000044: agent_radius=0.160 shape=stick aspect=2 object=0.430x0.215 walls=1 clearance=0.025 gap=0.370 slot=0.275 wall_thickness=0.130 mesh_walls=stl_mm
name: slot_test2_044
bounds: [-1.785, -0.990, 1.785, 0.990]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.589, -0.321]
object:
  shape: {box: [0.430, 0.215, 0.200]}
  start: [-0.882, -0.169]
goal: {center: [1.454, -0.588], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.496, 0.100, 0.4]}, pose: [-1.537, 0.380]}
  - {shape: {box: [0.954, 0.100, 0.4]}, pose: [-0.442, 0.380]}
  - {shape: {box: [0.131, 0.100, 0.4]}, pose: [0.231, 0.380]}
  - {shape: {box: [1.119, 0.100, 0.4]}, pose: [1.226, 0.380]}
  - {shape: {mesh: {file: meshes/slot_test2_044_wall1.stl, scale: 0.001}}, pose: [0.100, -0.928]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_044_wall2.stl, scale: 0.001}}, pose: [0.100, -0.080]}   # STL in mm
