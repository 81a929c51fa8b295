# slot_test2_025: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000025: agent_radius=0.100 shape=stick aspect=5 object=0.400x0.080 walls=2 clearance=0.049 gap=0.298 slot=0.140 wall_thickness=0.100 mesh_walls=stl_mm
name: slot_test2_025
bounds: [-2.085, -0.980, 2.085, 0.980]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.335, -0.609]
object:
  shape: {box: [0.400, 0.080, 0.200]}
  start: [-1.288, -0.247]
goal: {center: [1.143, 0.048], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.842, 0.100, 0.4]}, pose: [-1.664, 0.430]}
  - {shape: {box: [0.060, 0.100, 0.4]}, pose: [-0.915, 0.430]}
  - {shape: {box: [0.218, 0.100, 0.4]}, pose: [-0.676, 0.430]}
  - {shape: {box: [0.744, 0.100, 0.4]}, pose: [0.103, 0.430]}
  - {shape: {box: [0.433, 0.100, 0.4]}, pose: [0.792, 0.430]}
  - {shape: {box: [0.779, 0.100, 0.4]}, pose: [1.696, 0.430]}
  - {shape: {mesh: {file: meshes/slot_test2_025_wall1.stl, scale: 0.001}}, pose: [-0.835, -0.724]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_025_wall2.stl, scale: 0.001}}, pose: [-0.835, 0.076]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_025_wall3.stl, scale: 0.001}}, pose: [0.525, -0.731]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_025_wall4.stl, scale: 0.001}}, pose: [0.525, 0.069]}   # STL in mm
