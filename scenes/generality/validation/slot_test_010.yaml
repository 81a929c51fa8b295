# slot_test_010: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000010: agent_radius=0.140 shape=stick aspect=5 object=0.876x0.175 walls=4 clearance=0.030 gap=0.340 slot=0.235 wall_thickness=0.576
name: slot_test_010
bounds: [-6.217, -1.160, 6.217, 1.160]
robot: robots/disc_agent_r140.urdf
agent_start: [-4.939, -0.247]
object:
  shape: {box: [0.876, 0.175, 0.200]}
  start: [-4.984, -0.892]
goal: {center: [4.627, 0.128], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.576, 1.137, 0.4]}, pose: [-4.129, -0.592]}
  - {shape: {box: [0.576, 0.339, 0.4]}, pose: [-4.129, 0.381]}
  - {shape: {box: [0.576, 0.380, 0.4]}, pose: [-1.403, -0.970]}
  - {shape: {box: [0.576, 1.096, 0.4]}, pose: [-1.403, 0.002]}
  - {shape: {box: [0.576, 1.092, 0.4]}, pose: [1.123, -0.614]}
  - {shape: {box: [0.576, 0.384, 0.4]}, pose: [1.123, 0.358]}
  - {shape: {box: [0.576, 0.162, 0.4]}, pose: [3.799, -1.079]}
  - {shape: {box: [0.576, 1.314, 0.4]}, pose: [3.799, -0.107]}
  - {shape: {box: [0.925, 0.100, 0.4]}, pose: [-5.755, 0.500]}
  - {shape: {box: [0.535, 0.100, 0.4]}, pose: [-4.684, 0.500]}
  - {shape: {box: [1.650, 0.100, 0.4]}, pose: [-3.016, 0.500]}
  - {shape: {box: [0.160, 0.100, 0.4]}, pose: [-1.771, 0.500]}
  - {shape: {box: [1.300, 0.100, 0.4]}, pose: [-0.465, 0.500]}
  - {shape: {box: [0.310, 0.100, 0.4]}, pose: [0.680, 0.500]}
  - {shape: {box: [0.813, 0.100, 0.4]}, pose: [1.818, 0.500]}
  - {shape: {box: [0.947, 0.100, 0.4]}, pose: [3.037, 0.500]}
  - {shape: {box: [1.447, 0.100, 0.4]}, pose: [4.810, 0.500]}
  - {shape: {box: [0.343, 0.100, 0.4]}, pose: [6.045, 0.500]}
