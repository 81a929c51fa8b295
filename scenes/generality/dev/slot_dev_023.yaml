# slot_dev_023: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 23: agent_radius=0.210 shape=stick aspect=2 object=0.629x0.315 walls=1 clearance=0.041 gap=0.502 slot=0.375 wall_thickness=0.329 mesh_walls=stl_mm
name: slot_dev_023
bounds: [-2.325, -1.360, 2.325, 1.360]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.926, -0.159]
object:
  shape: {box: [0.629, 0.315, 0.200]}
  start: [-1.028, -0.836]
goal: {center: [0.962, 0.269], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.075, 0.100, 0.4]}, pose: [-2.287, 0.530]}
  - {shape: {box: [1.683, 0.100, 0.4]}, pose: [-0.906, 0.530]}
  - {shape: {box: [0.469, 0.100, 0.4]}, pose: [0.499, 0.530]}
  - {shape: {box: [1.089, 0.100, 0.4]}, pose: [1.780, 0.530]}
  - {shape: {mesh: {file: meshes/slot_dev_023_wall1.stl, scale: 0.001}}, pose: [0.100, -0.833]}   # STL in mm
  - {shape: {mesh: {file: meshes/slot_dev_023_wall2.stl, scale: 0.001}}, pose: [0.100, 0.324]}   # STL in mm
