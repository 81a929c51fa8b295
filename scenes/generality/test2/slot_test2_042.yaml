# slot_test2_042: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000042: agent_radius=0.120 shape=stick aspect=4 object=0.539x0.135 walls=2 clearance=0.025 gap=0.290 slot=0.195 wall_thickness=0.239
name: slot_test2_042
bounds: [-2.594, -0.915, 2.594, 0.915]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.829, 0.100]
object:
  shape: {box: [0.539, 0.135, 0.200]}
  start: [-1.595, -0.163]
goal: {center: [1.885, -0.068], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.239, 0.523, 0.4]}, pose: [-0.804, -0.653]}
  - {shape: {box: [0.239, 0.632, 0.4]}, pose: [-0.804, 0.119]}
  - {shape: {box: [0.239, 0.777, 0.4]}, pose: [0.854, -0.526]}
  - {shape: {box: [0.239, 0.378, 0.4]}, pose: [0.854, 0.246]}
  - {shape: {box: [0.279, 0.100, 0.4]}, pose: [-2.454, 0.385]}
  - {shape: {box: [1.101, 0.100, 0.4]}, pose: [-1.474, 0.385]}
  - {shape: {box: [1.066, 0.100, 0.4]}, pose: [-0.152, 0.385]}
  - {shape: {box: [0.064, 0.100, 0.4]}, pose: [0.703, 0.385]}
  - {shape: {box: [0.669, 0.100, 0.4]}, pose: [1.308, 0.385]}
  - {shape: {box: [0.661, 0.100, 0.4]}, pose: [2.264, 0.385]}
