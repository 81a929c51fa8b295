# slot_test_003: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000003: agent_radius=0.250 shape=stick aspect=2 object=0.761x0.381 walls=1 clearance=0.049 gap=0.598 slot=0.441 wall_thickness=0.461
name: slot_test_003
bounds: [-2.560, -1.435, 2.560, 1.435]
robot: robots/disc_agent_r250.urdf
agent_start: [-1.121, 0.071]
object:
  shape: {box: [0.761, 0.381, 0.200]}
  start: [-0.978, -0.560]
goal: {center: [1.171, -0.981], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.461, 0.905, 0.4]}, pose: [0.030, -0.982]}
  - {shape: {box: [0.461, 0.814, 0.4]}, pose: [0.030, 0.318]}
  - {shape: {box: [1.285, 0.100, 0.4]}, pose: [-1.918, 0.675]}
  - {shape: {box: [0.477, 0.100, 0.4]}, pose: [-0.439, 0.675]}
  - {shape: {box: [0.931, 0.100, 0.4]}, pose: [0.726, 0.675]}
  - {shape: {box: [0.771, 0.100, 0.4]}, pose: [2.175, 0.675]}
