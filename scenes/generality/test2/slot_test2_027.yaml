# slot_test2_027: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000027: agent_radius=0.240 shape=stick aspect=2 object=0.665x0.333 walls=3 clearance=0.024 gap=0.528 slot=0.393 wall_thickness=0.365 mesh_walls=stl_mm
name: slot_test2_027
bounds: [-4.968, -1.390, 4.968, 1.390]
robot: robots/disc_agent_r240.urdf
agent_start: [-4.542, 0.070]
object:
  shape: {box: [0.665, 0.333, 0.200]}
  start: [-4.082, -0.802]
goal: {center: [3.634, -0.320], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.544, 0.100, 0.4]}, pose: [-4.696, 0.500]}
  - {shape: {box: [1.018, 0.100, 0.4]}, pose: [-3.387, 0.500]}
  - {shape: {box: [0.391, 0.100, 0.4]}, pose: [-2.317, 0.500]}
  - {shape: {box: [1.501, 0.100, 0.4]}, pose: [-0.843, 0.500]}
  - {shape: {box: [1.349, 0.100, 0.4]}, pose: [0.947, 0.500]}
  - {shape: {box: [0.453, 0.100, 0.4]}, pose: [2.376, 0.500]}
  - {shape: {box: [0.836, 0.100, 0.4]}, pose: [3.386, 0.500]}
  - {shape: {box: [0.636, 0.100, 0.4]}, pose: [4.650, 0.500]}
  - {shape: {mesh: {file: meshes/slot_test2_027_wall1.stl, scale: 0.001}}, pose: [-2.695, -1.059]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_027_wall2.stl, scale: 0.001}}, pose: [-2.695, 0.108]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_027_wall3.stl, scale: 0.001}}, pose: [0.090, -0.842]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_027_wall4.stl, scale: 0.001}}, pose: [0.090, 0.324]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_027_wall5.stl, scale: 0.001}}, pose: [2.785, -0.759]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_027_wall6.stl, scale: 0.001}}, pose: [2.785, 0.407]}   # STL in mm
