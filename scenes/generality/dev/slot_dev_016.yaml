# slot_dev_016: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 16: agent_radius=0.170 shape=stick aspect=5 object=0.782x0.156 walls=1 clearance=0.031 gap=0.402 slot=0.216 wall_thickness=0.482
name: slot_dev_016
bounds: [-2.316, -1.130, 2.316, 1.130]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.508, 0.041]
object:
  shape: {box: [0.782, 0.156, 0.200]}
  start: [-1.343, -0.698]
goal: {center: [1.066, -0.787], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.482, 0.585, 0.4]}, pose: [0.095, -0.838]}
  - {shape: {box: [0.482, 0.669, 0.4]}, pose: [0.095, 0.005]}
  - {shape: {box: [1.507, 0.100, 0.4]}, pose: [-1.562, 0.290]}
  - {shape: {box: [0.261, 0.100, 0.4]}, pose: [-0.276, 0.290]}
  - {shape: {box: [0.403, 0.100, 0.4]}, pose: [0.538, 0.290]}
  - {shape: {box: [1.175, 0.100, 0.4]}, pose: [1.729, 0.290]}
