# slot_test2_007: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000007: agent_radius=0.220 shape=stick aspect=3 object=0.930x0.310 walls=1 clearance=0.035 gap=0.510 slot=0.370 wall_thickness=0.630 mesh_walls=stl_mm
name: slot_test2_007
bounds: [-2.620, -1.500, 2.620, 1.500]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.828, -0.093]
object:
  shape: {box: [0.930, 0.310, 0.200]}
  start: [-1.450, -0.504]
goal: {center: [1.819, -1.077], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.326, 0.100, 0.4]}, pose: [-2.457, 0.540]}
  - {shape: {box: [1.374, 0.100, 0.4]}, pose: [-1.097, 0.540]}
  - {shape: {box: [0.118, 0.100, 0.4]}, pose: [0.279, 0.540]}
  - {shape: {box: [1.772, 0.100, 0.4]}, pose: [1.734, 0.540]}
  - {shape: {mesh: {file: meshes/slot_test2_007_wall1.stl, scale: 0.001}}, pose: [-0.095, -1.296]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_test2_007_wall2.stl, scale: 0.001}}, pose: [-0.095, -0.066]}   # STL in mm
