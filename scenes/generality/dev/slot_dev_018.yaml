# slot_dev_018: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 18: agent_radius=0.160 shape=stick aspect=3 object=0.631x0.210 walls=3 clearance=0.026 gap=0.372 slot=0.270 wall_thickness=0.331
name: slot_dev_018
bounds: [-4.132, -1.065, 4.132, 1.065]
robot: robots/disc_agent_r160.urdf
agent_start: [-3.532, 0.043]
object:
  shape: {box: [0.631, 0.210, 0.200]}
  start: [-2.924, -0.841]
goal: {center: [3.035, -0.648], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.331, 0.865, 0.4]}, pose: [-2.126, -0.632]}
  - {shape: {box: [0.331, 0.355, 0.4]}, pose: [-2.126, 0.248]}
  - {shape: {box: [0.331, 0.899, 0.4]}, pose: [-0.105, -0.615]}
  - {shape: {box: [0.331, 0.321, 0.4]}, pose: [-0.105, 0.264]}
  - {shape: {box: [0.331, 0.191, 0.4]}, pose: [1.966, -0.969]}
  - {shape: {box: [0.331, 1.029, 0.4]}, pose: [1.966, -0.089]}
  - {shape: {box: [0.807, 0.100, 0.4]}, pose: [-3.728, 0.375]}
  - {shape: {box: [0.661, 0.100, 0.4]}, pose: [-2.622, 0.375]}
  - {shape: {box: [0.050, 0.100, 0.4]}, pose: [-1.936, 0.375]}
  - {shape: {box: [1.268, 0.100, 0.4]}, pose: [-0.905, 0.375]}
  - {shape: {box: [1.084, 0.100, 0.4]}, pose: [0.602, 0.375]}
  - {shape: {box: [0.284, 0.100, 0.4]}, pose: [1.658, 0.375]}
  - {shape: {box: [1.028, 0.100, 0.4]}, pose: [2.646, 0.375]}
  - {shape: {box: [0.600, 0.100, 0.4]}, pose: [3.832, 0.375]}
