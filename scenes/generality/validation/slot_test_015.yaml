# slot_test_015: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000015: agent_radius=0.240 shape=stick aspect=2 object=0.639x0.320 walls=3 clearance=0.033 gap=0.546 slot=0.380 wall_thickness=0.339
name: slot_test_015
bounds: [-4.829, -1.345, 4.829, 1.345]
robot: robots/disc_agent_r240.urdf
agent_start: [-3.403, -0.559]
object:
  shape: {box: [0.639, 0.320, 0.200]}
  start: [-3.248, -0.095]
goal: {center: [3.347, -0.245], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.339, 1.199, 0.4]}, pose: [-2.419, -0.746]}
  - {shape: {box: [0.339, 0.351, 0.4]}, pose: [-2.419, 0.409]}
  - {shape: {box: [0.339, 1.283, 0.4]}, pose: [0.000, -0.704]}
  - {shape: {box: [0.339, 0.267, 0.4]}, pose: [0.000, 0.451]}
  - {shape: {box: [0.339, 1.258, 0.4]}, pose: [2.509, -0.716]}
  - {shape: {box: [0.339, 0.292, 0.4]}, pose: [2.509, 0.439]}
  - {shape: {box: [0.521, 0.100, 0.4]}, pose: [-4.568, 0.535]}
  - {shape: {box: [1.173, 0.100, 0.4]}, pose: [-3.175, 0.535]}
  - {shape: {box: [0.695, 0.100, 0.4]}, pose: [-1.902, 0.535]}
  - {shape: {box: [0.839, 0.100, 0.4]}, pose: [-0.589, 0.535]}
  - {shape: {box: [0.064, 0.100, 0.4]}, pose: [0.202, 0.535]}
  - {shape: {box: [1.560, 0.100, 0.4]}, pose: [1.559, 0.535]}
  - {shape: {box: [0.895, 0.100, 0.4]}, pose: [3.126, 0.535]}
  - {shape: {box: [0.709, 0.100, 0.4]}, pose: [4.474, 0.535]}
