# slot_test_012: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000012: agent_radius=0.230 shape=stick aspect=5 object=1.054x0.211 walls=2 clearance=0.031 gap=0.522 slot=0.271 wall_thickness=0.754
name: slot_test_012
bounds: [-4.399, -1.265, 4.399, 1.265]
robot: robots/disc_agent_r230.urdf
agent_start: [-3.954, -0.680]
object:
  shape: {box: [1.054, 0.211, 0.200]}
  start: [-2.698, -0.352]
goal: {center: [2.861, 0.091], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.754, 0.949, 0.4]}, pose: [-1.712, -0.791]}
  - {shape: {box: [0.754, 0.530, 0.4]}, pose: [-1.712, 0.220]}
  - {shape: {box: [0.754, 0.887, 0.4]}, pose: [1.432, -0.822]}
  - {shape: {box: [0.754, 0.593, 0.4]}, pose: [1.432, 0.189]}
  - {shape: {box: [0.645, 0.100, 0.4]}, pose: [-4.077, 0.435]}
  - {shape: {box: [1.143, 0.100, 0.4]}, pose: [-2.660, 0.435]}
  - {shape: {box: [1.348, 0.100, 0.4]}, pose: [-0.661, 0.435]}
  - {shape: {box: [0.520, 0.100, 0.4]}, pose: [0.795, 0.435]}
  - {shape: {box: [1.316, 0.100, 0.4]}, pose: [2.467, 0.435]}
  - {shape: {box: [0.752, 0.100, 0.4]}, pose: [4.023, 0.435]}
