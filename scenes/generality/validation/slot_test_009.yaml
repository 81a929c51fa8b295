# slot_test_009: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000009: agent_radius=0.120 shape=stick aspect=3 object=0.402x0.134 walls=1 clearance=0.030 gap=0.300 slot=0.194 wall_thickness=0.102 mesh_walls=stl_mm
name: slot_test_009
bounds: [-1.486, -0.965, 1.486, 0.965]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.031, 0.144]
object:
  shape: {box: [0.402, 0.134, 0.200]}
  start: [-0.366, -0.010]
goal: {center: [0.716, -0.306], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.792, 0.100, 0.4]}, pose: [-1.090, 0.465]}
  - {shape: {box: [0.548, 0.100, 0.4]}, pose: [-0.120, 0.465]}
  - {shape: {box: [0.610, 0.100, 0.4]}, pose: [0.561, 0.465]}
  - {shape: {box: [0.320, 0.100, 0.4]}, pose: [1.326, 0.465]}
  - {shape: {mesh: {file: meshes/slot_test_009_wall1.stl, scale: 0.001}}, pose: [0.205, -0.629]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test_009_wall2.stl, scale: 0.001}}, pose: [0.205, 0.208]}   # STL in mm
