# slot_test2_029: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000029: agent_radius=0.100 shape=stick aspect=4 object=0.368x0.092 walls=4 clearance=0.037 gap=0.274 slot=0.152 wall_thickness=0.068
name: slot_test2_029
bounds: [-3.336, -0.915, 3.336, 0.915]
robot: robots/disc_agent_r100.urdf
agent_start: [-2.989, 0.167]
object:
  shape: {box: [0.368, 0.092, 0.200]}
  start: [-2.405, -0.224]
goal: {center: [2.763, -0.328], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.068, 0.604, 0.4]}, pose: [-2.132, -0.613]}
  - {shape: {box: [0.068, 0.604, 0.4]}, pose: [-2.132, 0.143]}
  - {shape: {box: [0.068, 0.237, 0.4]}, pose: [-0.674, -0.796]}
  - {shape: {box: [0.068, 0.971, 0.4]}, pose: [-0.674, -0.040]}
  - {shape: {box: [0.068, 0.507, 0.4]}, pose: [0.904, -0.661]}
  - {shape: {box: [0.068, 0.701, 0.4]}, pose: [0.904, 0.095]}
  - {shape: {box: [0.068, 0.184, 0.4]}, pose: [2.212, -0.823]}
  - {shape: {box: [0.068, 1.024, 0.4]}, pose: [2.212, -0.067]}
  - {shape: {box: [0.368, 0.100, 0.4]}, pose: [-3.152, 0.395]}
  - {shape: {box: [0.528, 0.100, 0.4]}, pose: [-2.430, 0.395]}
  - {shape: {box: [0.520, 0.100, 0.4]}, pose: [-1.838, 0.395]}
  - {shape: {box: [0.596, 0.100, 0.4]}, pose: [-1.006, 0.395]}
  - {shape: {box: [0.234, 0.100, 0.4]}, pose: [-0.523, 0.395]}
  - {shape: {box: [1.002, 0.100, 0.4]}, pose: [0.369, 0.395]}
  - {shape: {box: [0.445, 0.100, 0.4]}, pose: [1.161, 0.395]}
  - {shape: {box: [0.521, 0.100, 0.4]}, pose: [1.918, 0.395]}
  - {shape: {box: [0.382, 0.100, 0.4]}, pose: [2.437, 0.395]}
  - {shape: {box: [0.434, 0.100, 0.4]}, pose: [3.119, 0.395]}
