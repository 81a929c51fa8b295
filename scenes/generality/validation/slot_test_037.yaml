# slot_test_037: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000037: agent_radius=0.110 shape=stick aspect=4 object=0.420x0.105 walls=4 clearance=0.016 gap=0.252 slot=0.165 wall_thickness=0.120
name: slot_test_037
bounds: [-3.600, -0.940, 3.600, 0.940]
robot: robots/disc_agent_r110.urdf
agent_start: [-3.366, -0.769]
object:
  shape: {box: [0.420, 0.105, 0.200]}
  start: [-2.620, -0.109]
goal: {center: [2.846, -0.405], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.120, 0.504, 0.4]}, pose: [-2.300, -0.688]}
  - {shape: {box: [0.120, 0.521, 0.4]}, pose: [-2.300, -0.010]}
  - {shape: {box: [0.120, 0.617, 0.4]}, pose: [-0.710, -0.631]}
  - {shape: {box: [0.120, 0.408, 0.4]}, pose: [-0.710, 0.046]}
  - {shape: {box: [0.120, 0.220, 0.4]}, pose: [0.790, -0.830]}
  - {shape: {box: [0.120, 0.806, 0.4]}, pose: [0.790, -0.153]}
  - {shape: {box: [0.120, 0.520, 0.4]}, pose: [2.200, -0.680]}
  - {shape: {box: [0.120, 0.505, 0.4]}, pose: [2.200, -0.002]}
  - {shape: {box: [0.858, 0.100, 0.4]}, pose: [-3.171, 0.200]}
  - {shape: {box: [0.130, 0.100, 0.4]}, pose: [-2.425, 0.200]}
  - {shape: {box: [0.293, 0.100, 0.4]}, pose: [-2.094, 0.200]}
  - {shape: {box: [0.925, 0.100, 0.4]}, pose: [-1.232, 0.200]}
  - {shape: {box: [0.456, 0.100, 0.4]}, pose: [-0.422, 0.200]}
  - {shape: {box: [0.672, 0.100, 0.4]}, pose: [0.394, 0.200]}
  - {shape: {box: [0.371, 0.100, 0.4]}, pose: [1.036, 0.200]}
  - {shape: {box: [0.667, 0.100, 0.4]}, pose: [1.806, 0.200]}
  - {shape: {box: [0.119, 0.100, 0.4]}, pose: [2.320, 0.200]}
  - {shape: {box: [0.969, 0.100, 0.4]}, pose: [3.116, 0.200]}
