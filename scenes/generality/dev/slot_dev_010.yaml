# slot_dev_010: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 10: agent_radius=0.110 shape=stick aspect=4 object=0.435x0.109 walls=1 clearance=0.033 gap=0.286 slot=0.169 wall_thickness=0.135
name: slot_dev_010
bounds: [-1.343, -1.000, 1.343, 1.000]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.109, -0.842]
object:
  shape: {box: [0.435, 0.109, 0.200]}
  start: [-0.498, -0.465]
goal: {center: [1.065, -0.186], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.135, 0.724, 0.4]}, pose: [0.075, -0.638]}
  - {shape: {box: [0.135, 0.468, 0.4]}, pose: [0.075, 0.126]}
  - {shape: {box: [0.071, 0.100, 0.4]}, pose: [-1.307, 0.310]}
  - {shape: {box: [0.993, 0.100, 0.4]}, pose: [-0.489, 0.310]}
  - {shape: {box: [0.327, 0.100, 0.4]}, pose: [0.306, 0.310]}
  - {shape: {box: [0.587, 0.100, 0.4]}, pose: [1.049, 0.310]}
