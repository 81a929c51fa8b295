# slot_test_008: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000008: agent_radius=0.210 shape=stick aspect=5 object=0.692x0.138 walls=4 clearance=0.045 gap=0.510 slot=0.198 wall_thickness=0.392
name: slot_test_008
bounds: [-5.879, -1.125, 5.879, 1.125]
robot: robots/disc_agent_r210.urdf
agent_start: [-4.806, -0.272]
object:
  shape: {box: [0.692, 0.138, 0.200]}
  start: [-5.054, -0.693]
goal: {center: [4.104, -0.061], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.392, 0.382, 0.4]}, pose: [-3.653, -0.934]}
  - {shape: {box: [0.392, 0.910, 0.4]}, pose: [-3.653, -0.090]}
  - {shape: {box: [0.392, 0.591, 0.4]}, pose: [-1.281, -0.830]}
  - {shape: {box: [0.392, 0.701, 0.4]}, pose: [-1.281, 0.014]}
  - {shape: {box: [0.392, 0.976, 0.4]}, pose: [1.151, -0.637]}
  - {shape: {box: [0.392, 0.316, 0.4]}, pose: [1.151, 0.207]}
  - {shape: {box: [0.392, 0.856, 0.4]}, pose: [3.493, -0.697]}
  - {shape: {box: [0.392, 0.436, 0.4]}, pose: [3.493, 0.147]}
  - {shape: {box: [0.645, 0.100, 0.4]}, pose: [-5.556, 0.315]}
  - {shape: {box: [0.875, 0.100, 0.4]}, pose: [-4.287, 0.315]}
  - {shape: {box: [0.134, 0.100, 0.4]}, pose: [-3.390, 0.315]}
  - {shape: {box: [1.336, 0.100, 0.4]}, pose: [-2.145, 0.315]}
  - {shape: {box: [0.060, 0.100, 0.4]}, pose: [-1.055, 0.315]}
  - {shape: {box: [1.470, 0.100, 0.4]}, pose: [0.220, 0.315]}
  - {shape: {box: [1.090, 0.100, 0.4]}, pose: [1.892, 0.315]}
  - {shape: {box: [0.350, 0.100, 0.4]}, pose: [3.122, 0.315]}
  - {shape: {box: [1.525, 0.100, 0.4]}, pose: [4.452, 0.315]}
  - {shape: {box: [0.155, 0.100, 0.4]}, pose: [5.801, 0.315]}
