# slot_test_035: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000035: agent_radius=0.250 shape=stick aspect=3 object=0.751x0.250 walls=2 clearance=0.033 gap=0.566 slot=0.310 wall_thickness=0.451
name: slot_test_035
bounds: [-3.881, -1.395, 3.881, 1.395]
robot: robots/disc_agent_r250.urdf
agent_start: [-3.421, -0.367]
object:
  shape: {box: [0.751, 0.250, 0.200]}
  start: [-2.250, -0.250]
goal: {center: [2.145, 0.106], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.451, 0.503, 0.4]}, pose: [-1.275, -1.143]}
  - {shape: {box: [0.451, 1.097, 0.4]}, pose: [-1.275, -0.033]}
  - {shape: {box: [0.451, 0.933, 0.4]}, pose: [1.406, -0.928]}
  - {shape: {box: [0.451, 0.667, 0.4]}, pose: [1.406, 0.182]}
  - {shape: {box: [1.574, 0.100, 0.4]}, pose: [-3.094, 0.465]}
  - {shape: {box: [0.240, 0.100, 0.4]}, pose: [-1.621, 0.465]}
  - {shape: {box: [0.154, 0.100, 0.4]}, pose: [-0.973, 0.465]}
  - {shape: {box: [1.510, 0.100, 0.4]}, pose: [0.425, 0.465]}
  - {shape: {box: [0.919, 0.100, 0.4]}, pose: [2.091, 0.465]}
  - {shape: {box: [0.765, 0.100, 0.4]}, pose: [3.499, 0.465]}
