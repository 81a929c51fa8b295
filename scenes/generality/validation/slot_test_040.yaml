# slot_test_040: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000040: agent_radius=0.100 shape=stick aspect=4 object=0.361x0.090 walls=2 clearance=0.045 gap=0.290 slot=0.150 wall_thickness=0.061
name: slot_test_040
bounds: [-2.296, -0.980, 2.296, 0.980]
robot: robots/disc_agent_r100.urdf
agent_start: [-0.943, -0.192]
object:
  shape: {box: [0.361, 0.090, 0.200]}
  start: [-1.386, 0.175]
goal: {center: [1.564, 0.059], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.061, 0.590, 0.4]}, pose: [-0.775, -0.685]}
  - {shape: {box: [0.061, 0.790, 0.4]}, pose: [-0.775, 0.155]}
  - {shape: {box: [0.061, 0.738, 0.4]}, pose: [0.836, -0.611]}
  - {shape: {box: [0.061, 0.642, 0.4]}, pose: [0.836, 0.229]}
  - {shape: {box: [0.888, 0.100, 0.4]}, pose: [-1.852, 0.500]}
  - {shape: {box: [0.312, 0.100, 0.4]}, pose: [-0.962, 0.500]}
  - {shape: {box: [0.432, 0.100, 0.4]}, pose: [-0.529, 0.500]}
  - {shape: {box: [0.828, 0.100, 0.4]}, pose: [0.391, 0.500]}
  - {shape: {box: [0.853, 0.100, 0.4]}, pose: [1.292, 0.500]}
  - {shape: {box: [0.287, 0.100, 0.4]}, pose: [2.152, 0.500]}
