# slot_test2_019: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000019: agent_radius=0.190 shape=stick aspect=5 object=1.120x0.224 walls=4 clearance=0.020 gap=0.420 slot=0.284 wall_thickness=0.820
name: slot_test2_019
bounds: [-8.115, -1.225, 8.115, 1.225]
robot: robots/disc_agent_r190.urdf
agent_start: [-7.893, -0.368]
object:
  shape: {box: [1.120, 0.224, 0.200]}
  start: [-6.576, -0.216]
goal: {center: [7.078, -0.849], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.820, 1.029, 0.4]}, pose: [-5.095, -0.711]}
  - {shape: {box: [0.820, 0.407, 0.4]}, pose: [-5.095, 0.292]}
  - {shape: {box: [0.820, 1.097, 0.4]}, pose: [-1.615, -0.677]}
  - {shape: {box: [0.820, 0.339, 0.4]}, pose: [-1.615, 0.326]}
  - {shape: {box: [0.820, 0.362, 0.4]}, pose: [1.585, -1.044]}
  - {shape: {box: [0.820, 1.074, 0.4]}, pose: [1.585, -0.042]}
  - {shape: {box: [0.820, 0.697, 0.4]}, pose: [5.045, -0.877]}
  - {shape: {box: [0.820, 0.739, 0.4]}, pose: [5.045, 0.125]}
  - {shape: {box: [0.222, 0.100, 0.4]}, pose: [-8.004, 0.445]}
  - {shape: {box: [1.968, 0.100, 0.4]}, pose: [-6.489, 0.445]}
  - {shape: {box: [1.809, 0.100, 0.4]}, pose: [-3.780, 0.445]}
  - {shape: {box: [0.431, 0.100, 0.4]}, pose: [-2.241, 0.445]}
  - {shape: {box: [0.680, 0.100, 0.4]}, pose: [-0.865, 0.445]}
  - {shape: {box: [1.280, 0.100, 0.4]}, pose: [0.535, 0.445]}
  - {shape: {box: [0.882, 0.100, 0.4]}, pose: [2.436, 0.445]}
  - {shape: {box: [1.338, 0.100, 0.4]}, pose: [3.966, 0.445]}
  - {shape: {box: [1.772, 0.100, 0.4]}, pose: [6.341, 0.445]}
  - {shape: {box: [0.468, 0.100, 0.4]}, pose: [7.881, 0.445]}
