# slot_test2_010: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000010: agent_radius=0.110 shape=stick aspect=4 object=0.470x0.118 walls=4 clearance=0.017 gap=0.254 slot=0.178 wall_thickness=0.170
name: slot_test2_010
bounds: [-3.785, -0.840, 3.785, 0.840]
robot: robots/disc_agent_r110.urdf
agent_start: [-3.562, -0.071]
object:
  shape: {box: [0.470, 0.118, 0.200]}
  start: [-2.788, 0.067]
goal: {center: [2.963, -0.225], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.170, 0.263, 0.4]}, pose: [-2.320, -0.709]}
  - {shape: {box: [0.170, 0.729, 0.4]}, pose: [-2.320, -0.034]}
  - {shape: {box: [0.170, 0.151, 0.4]}, pose: [-0.900, -0.765]}
  - {shape: {box: [0.170, 0.841, 0.4]}, pose: [-0.900, -0.091]}
  - {shape: {box: [0.170, 0.444, 0.4]}, pose: [0.850, -0.618]}
  - {shape: {box: [0.170, 0.548, 0.4]}, pose: [0.850, 0.056]}
  - {shape: {box: [0.170, 0.589, 0.4]}, pose: [2.480, -0.546]}
  - {shape: {box: [0.170, 0.403, 0.4]}, pose: [2.480, 0.129]}
  - {shape: {box: [0.306, 0.100, 0.4]}, pose: [-3.632, 0.280]}
  - {shape: {box: [0.820, 0.100, 0.4]}, pose: [-2.815, 0.280]}
  - {shape: {box: [0.302, 0.100, 0.4]}, pose: [-2.084, 0.280]}
  - {shape: {box: [0.694, 0.100, 0.4]}, pose: [-1.332, 0.280]}
  - {shape: {box: [1.088, 0.100, 0.4]}, pose: [-0.271, 0.280]}
  - {shape: {box: [0.238, 0.100, 0.4]}, pose: [0.646, 0.280]}
  - {shape: {box: [0.352, 0.100, 0.4]}, pose: [1.111, 0.280]}
  - {shape: {box: [0.854, 0.100, 0.4]}, pose: [1.968, 0.280]}
  - {shape: {box: [0.428, 0.100, 0.4]}, pose: [2.779, 0.280]}
  - {shape: {box: [0.538, 0.100, 0.4]}, pose: [3.516, 0.280]}
