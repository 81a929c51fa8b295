# slot_test_027: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000027: agent_radius=0.230 shape=stick aspect=5 object=0.834x0.167 walls=2 clearance=0.037 gap=0.534 slot=0.227 wall_thickness=0.534
name: slot_test_027
bounds: [-3.854, -1.235, 3.854, 1.235]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.399, -0.799]
object:
  shape: {box: [0.834, 0.167, 0.200]}
  start: [-2.747, -0.159]
goal: {center: [2.362, -0.394], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.534, 0.418, 0.4]}, pose: [-1.417, -1.026]}
  - {shape: {box: [0.534, 1.165, 0.4]}, pose: [-1.417, -0.008]}
  - {shape: {box: [0.534, 0.573, 0.4]}, pose: [1.517, -0.949]}
  - {shape: {box: [0.534, 1.010, 0.4]}, pose: [1.517, 0.070]}
  - {shape: {box: [1.434, 0.100, 0.4]}, pose: [-3.137, 0.525]}
  - {shape: {box: [0.202, 0.100, 0.4]}, pose: [-1.785, 0.525]}
  - {shape: {box: [0.557, 0.100, 0.4]}, pose: [-0.871, 0.525]}
  - {shape: {box: [1.309, 0.100, 0.4]}, pose: [0.596, 0.525]}
  - {shape: {box: [1.205, 0.100, 0.4]}, pose: [2.386, 0.525]}
  - {shape: {box: [0.331, 0.100, 0.4]}, pose: [3.688, 0.525]}
