# slot_test_022: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000022: agent_radius=0.120 shape=stick aspect=3 object=0.391x0.130 walls=4 clearance=0.026 gap=0.292 slot=0.190 wall_thickness=0.091
name: slot_test_022
bounds: [-3.432, -1.095, 3.432, 1.095]
robot: robots/disc_agent_r120.urdf
agent_start: [-2.503, -0.889]
object:
  shape: {box: [0.391, 0.130, 0.200]}
  start: [-2.771, -0.644]
goal: {center: [3.056, 0.015], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.091, 0.758, 0.4]}, pose: [-2.167, -0.716]}
  - {shape: {box: [0.091, 0.752, 0.4]}, pose: [-2.167, 0.229]}
  - {shape: {box: [0.091, 0.305, 0.4]}, pose: [-0.726, -0.943]}
  - {shape: {box: [0.091, 1.205, 0.4]}, pose: [-0.726, 0.002]}
  - {shape: {box: [0.091, 0.286, 0.4]}, pose: [0.595, -0.952]}
  - {shape: {box: [0.091, 1.224, 0.4]}, pose: [0.595, -0.007]}
  - {shape: {box: [0.091, 1.063, 0.4]}, pose: [1.986, -0.564]}
  - {shape: {box: [0.091, 0.447, 0.4]}, pose: [1.986, 0.381]}
  - {shape: {box: [0.728, 0.100, 0.4]}, pose: [-3.068, 0.555]}
  - {shape: {box: [0.200, 0.100, 0.4]}, pose: [-2.312, 0.555]}
  - {shape: {box: [0.126, 0.100, 0.4]}, pose: [-2.058, 0.555]}
  - {shape: {box: [0.932, 0.100, 0.4]}, pose: [-1.237, 0.555]}
  - {shape: {box: [0.706, 0.100, 0.4]}, pose: [-0.327, 0.555]}
  - {shape: {box: [0.232, 0.100, 0.4]}, pose: [0.434, 0.555]}
  - {shape: {box: [0.619, 0.100, 0.4]}, pose: [0.950, 0.555]}
  - {shape: {box: [0.389, 0.100, 0.4]}, pose: [1.746, 0.555]}
  - {shape: {box: [0.208, 0.100, 0.4]}, pose: [2.136, 0.555]}
  - {shape: {box: [0.900, 0.100, 0.4]}, pose: [2.982, 0.555]}
