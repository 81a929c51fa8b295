# slot_test2_014: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000014: agent_radius=0.190 shape=stick aspect=4 object=0.958x0.240 walls=3 clearance=0.021 gap=0.422 slot=0.300 wall_thickness=0.658 mesh_walls=stl_mm
name: slot_test2_014
bounds: [-5.647, -1.215, 5.647, 1.215]
robot: robots/disc_agent_r190.urdf
agent_start: [-3.528, -0.210]
object:
  shape: {box: [0.958, 0.240, 0.200]}
  start: [-4.368, -0.552]
goal: {center: [4.958, 0.051], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.886, 0.100, 0.4]}, pose: [-5.204, 0.325]}
  - {shape: {box: [1.102, 0.100, 0.4]}, pose: [-3.788, 0.325]}
  - {shape: {box: [1.464, 0.100, 0.4]}, pose: [-1.847, 0.325]}
  - {shape: {box: [0.164, 0.100, 0.4]}, pose: [-0.611, 0.325]}
  - {shape: {box: [1.166, 0.100, 0.4]}, pose: [0.712, 0.325]}
  - {shape: {box: [0.802, 0.100, 0.4]}, pose: [2.118, 0.325]}
  - {shape: {box: [1.072, 0.100, 0.4]}, pose: [3.713, 0.325]}
  - {shape: {box: [0.976, 0.100, 0.4]}, pose: [5.159, 0.325]}
  - {shape: {mesh: {file: meshes/slot_test2_014_wall1.stl, scale: 0.001}}, pose: [-2.908, -0.905]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_014_wall2.stl, scale: 0.001}}, pose: [-2.908, 0.040]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_014_wall3.stl, scale: 0.001}}, pose: [-0.200, -0.832]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_014_wall4.stl, scale: 0.001}}, pose: [-0.200, 0.113]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_014_wall5.stl, scale: 0.001}}, pose: [2.848, -1.069]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_014_wall6.stl, scale: 0.001}}, pose: [2.848, -0.124]}   # STL in mm
