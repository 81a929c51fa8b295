# slot_dev_013: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 13: agent_radius=0.140 shape=stick aspect=5 object=0.774x0.155 walls=1 clearance=0.026 gap=0.332 slot=0.215 wall_thickness=0.474
name: slot_dev_013
bounds: [-2.152, -0.975, 2.152, 0.975]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.663, -0.165]
object:
  shape: {box: [0.774, 0.155, 0.200]}
  start: [-0.879, -0.690]
goal: {center: [0.914, -0.599], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.474, 0.238, 0.4]}, pose: [-0.075, -0.856]}
  - {shape: {box: [0.474, 0.796, 0.4]}, pose: [-0.075, -0.123]}
  - {shape: {box: [0.649, 0.100, 0.4]}, pose: [-1.828, 0.225]}
  - {shape: {box: [0.859, 0.100, 0.4]}, pose: [-0.742, 0.225]}
  - {shape: {box: [0.901, 0.100, 0.4]}, pose: [0.612, 0.225]}
  - {shape: {box: [0.757, 0.100, 0.4]}, pose: [1.773, 0.225]}
