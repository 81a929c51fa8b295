# slot_test2_032: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000032: agent_radius=0.200 shape=stick aspect=2 object=0.590x0.295 walls=4 clearance=0.041 gap=0.482 slot=0.355 wall_thickness=0.290
name: slot_test2_032
bounds: [-5.435, -1.420, 5.435, 1.420]
robot: robots/disc_agent_r200.urdf
agent_start: [-5.108, -0.256]
object:
  shape: {box: [0.590, 0.295, 0.200]}
  start: [-3.979, -0.463]
goal: {center: [5.053, 0.208], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.290, 0.551, 0.4]}, pose: [-3.200, -1.144]}
  - {shape: {box: [0.290, 1.083, 0.4]}, pose: [-3.200, 0.028]}
  - {shape: {box: [0.290, 0.978, 0.4]}, pose: [-0.900, -0.931]}
  - {shape: {box: [0.290, 0.657, 0.4]}, pose: [-0.900, 0.242]}
  - {shape: {box: [0.290, 0.287, 0.4]}, pose: [1.510, -1.277]}
  - {shape: {box: [0.290, 1.349, 0.4]}, pose: [1.510, -0.104]}
  - {shape: {box: [0.290, 1.222, 0.4]}, pose: [3.510, -0.809]}
  - {shape: {box: [0.290, 0.413, 0.4]}, pose: [3.510, 0.363]}
  - {shape: {box: [0.328, 0.100, 0.4]}, pose: [-5.271, 0.520]}
  - {shape: {box: [1.280, 0.100, 0.4]}, pose: [-3.985, 0.520]}
  - {shape: {box: [0.689, 0.100, 0.4]}, pose: [-2.710, 0.520]}
  - {shape: {box: [0.839, 0.100, 0.4]}, pose: [-1.464, 0.520]}
  - {shape: {box: [0.205, 0.100, 0.4]}, pose: [-0.652, 0.520]}
  - {shape: {box: [1.433, 0.100, 0.4]}, pose: [0.649, 0.520]}
  - {shape: {box: [0.111, 0.100, 0.4]}, pose: [1.711, 0.520]}
  - {shape: {box: [1.117, 0.100, 0.4]}, pose: [2.807, 0.520]}
  - {shape: {box: [0.623, 0.100, 0.4]}, pose: [3.966, 0.520]}
  - {shape: {box: [0.675, 0.100, 0.4]}, pose: [5.097, 0.520]}
