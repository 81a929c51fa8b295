# slot_test2_003: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000003: agent_radius=0.180 shape=stick aspect=5 object=0.693x0.139 walls=2 clearance=0.032 gap=0.424 slot=0.199 wall_thickness=0.393 mesh_walls=stl_mm
name: slot_test2_003
bounds: [-3.248, -1.100, 3.248, 1.100]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.939, -0.354]
object:
  shape: {box: [0.693, 0.139, 0.200]}
  start: [-2.330, -0.737]
goal: {center: [2.325, -0.511], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.527, 0.100, 0.4]}, pose: [-2.984, 0.300]}
  - {shape: {box: [0.819, 0.100, 0.4]}, pose: [-1.887, 0.300]}
  - {shape: {box: [0.286, 0.100, 0.4]}, pose: [-0.942, 0.300]}
  - {shape: {box: [1.400, 0.100, 0.4]}, pose: [0.325, 0.300]}
  - {shape: {box: [0.894, 0.100, 0.4]}, pose: [1.865, 0.300]}
  - {shape: {box: [0.512, 0.100, 0.4]}, pose: [2.992, 0.300]}
  - {shape: {mesh: {file: meshes/slot_test2_003_wall1.stl, scale: 0.001}}, pose: [-1.281, -0.704]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_003_wall2.stl, scale: 0.001}}, pose: [-1.281, 0.120]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_003_wall3.stl, scale: 0.001}}, pose: [1.222, -1.001]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_003_wall4.stl, scale: 0.001}}, pose: [1.222, -0.176]}   # STL in mm
