# slot_test_047: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000047: agent_radius=0.250 shape=stick aspect=2 object=0.764x0.382 walls=4 clearance=0.038 gap=0.576 slot=0.442 wall_thickness=0.464
name: slot_test_047
bounds: [-6.528, -1.560, 6.528, 1.560]
robot: robots/disc_agent_r250.urdf
agent_start: [-5.068, -1.046]
object:
  shape: {box: [0.764, 0.382, 0.200]}
  start: [-4.980, 0.009]
goal: {center: [5.032, 0.174], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.464, 0.829, 0.4]}, pose: [-4.166, -1.145]}
  - {shape: {box: [0.464, 1.009, 0.4]}, pose: [-4.166, 0.216]}
  - {shape: {box: [0.464, 1.197, 0.4]}, pose: [-1.282, -0.962]}
  - {shape: {box: [0.464, 0.641, 0.4]}, pose: [-1.282, 0.400]}
  - {shape: {box: [0.464, 0.403, 0.4]}, pose: [1.562, -1.359]}
  - {shape: {box: [0.464, 1.435, 0.4]}, pose: [1.562, 0.002]}
  - {shape: {box: [0.464, 1.196, 0.4]}, pose: [4.156, -0.962]}
  - {shape: {box: [0.464, 0.642, 0.4]}, pose: [4.156, 0.399]}
  - {shape: {box: [0.170, 0.100, 0.4]}, pose: [-6.443, 0.670]}
  - {shape: {box: [1.384, 0.100, 0.4]}, pose: [-5.090, 0.670]}
  - {shape: {box: [1.046, 0.100, 0.4]}, pose: [-3.411, 0.670]}
  - {shape: {box: [0.798, 0.100, 0.4]}, pose: [-1.913, 0.670]}
  - {shape: {box: [0.733, 0.100, 0.4]}, pose: [-0.683, 0.670]}
  - {shape: {box: [1.071, 0.100, 0.4]}, pose: [0.795, 0.670]}
  - {shape: {box: [1.405, 0.100, 0.4]}, pose: [2.497, 0.670]}
  - {shape: {box: [0.149, 0.100, 0.4]}, pose: [3.849, 0.670]}
  - {shape: {box: [0.692, 0.100, 0.4]}, pose: [4.734, 0.670]}
  - {shape: {box: [0.872, 0.100, 0.4]}, pose: [6.092, 0.670]}
