# slot_dev_020: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 20: agent_radius=0.140 shape=stick aspect=5 object=0.814x0.163 walls=3 clearance=0.030 gap=0.340 slot=0.223 wall_thickness=0.514
name: slot_dev_020
bounds: [-4.251, -1.045, 4.251, 1.045]
robot: robots/disc_agent_r140.urdf
agent_start: [-3.574, -0.781]
object:
  shape: {box: [0.814, 0.163, 0.200]}
  start: [-3.092, -0.169]
goal: {center: [3.754, -0.393], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.514, 0.293, 0.4]}, pose: [-2.274, -0.899]}
  - {shape: {box: [0.514, 0.825, 0.4]}, pose: [-2.274, -0.117]}
  - {shape: {box: [0.514, 0.246, 0.4]}, pose: [0.130, -0.922]}
  - {shape: {box: [0.514, 0.871, 0.4]}, pose: [0.130, -0.140]}
  - {shape: {box: [0.514, 0.485, 0.4]}, pose: [2.324, -0.802]}
  - {shape: {box: [0.514, 0.632, 0.4]}, pose: [2.324, -0.021]}
  - {shape: {box: [0.767, 0.100, 0.4]}, pose: [-3.867, 0.245]}
  - {shape: {box: [0.613, 0.100, 0.4]}, pose: [-2.837, 0.245]}
  - {shape: {box: [0.566, 0.100, 0.4]}, pose: [-1.734, 0.245]}
  - {shape: {box: [0.984, 0.100, 0.4]}, pose: [-0.619, 0.245]}
  - {shape: {box: [0.256, 0.100, 0.4]}, pose: [0.515, 0.245]}
  - {shape: {box: [1.084, 0.100, 0.4]}, pose: [1.525, 0.245]}
  - {shape: {box: [0.762, 0.100, 0.4]}, pose: [2.962, 0.245]}
  - {shape: {box: [0.568, 0.100, 0.4]}, pose: [3.967, 0.245]}
