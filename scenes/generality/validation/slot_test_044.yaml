# slot_test_044: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000044: agent_radius=0.150 shape=stick aspect=4 object=0.702x0.176 walls=1 clearance=0.023 gap=0.346 slot=0.236 wall_thickness=0.402
name: slot_test_044
bounds: [-2.111, -1.195, 2.111, 1.195]
robot: robots/disc_agent_r150.urdf
agent_start: [-0.208, -0.366]
object:
  shape: {box: [0.702, 0.176, 0.200]}
  start: [-0.967, -0.352]
goal: {center: [1.170, -0.538], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.402, 0.203, 0.4]}, pose: [0.190, -1.094]}
  - {shape: {box: [0.402, 1.401, 0.4]}, pose: [0.190, -0.056]}
  - {shape: {box: [0.766, 0.100, 0.4]}, pose: [-1.728, 0.595]}
  - {shape: {box: [0.988, 0.100, 0.4]}, pose: [-0.505, 0.595]}
  - {shape: {box: [0.725, 0.100, 0.4]}, pose: [0.753, 0.595]}
  - {shape: {box: [0.649, 0.100, 0.4]}, pose: [1.786, 0.595]}
