# slot_test2_012: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000012: agent_radius=0.200 shape=stick aspect=3 object=0.888x0.296 walls=1 clearance=0.035 gap=0.470 slot=0.356 wall_thickness=0.588
name: slot_test2_012
bounds: [-2.424, -1.260, 2.424, 1.260]
robot: robots/disc_agent_r200.urdf
agent_start: [-0.618, -0.047]
object:
  shape: {box: [0.888, 0.296, 0.200]}
  start: [-1.530, 0.197]
goal: {center: [1.203, -0.507], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.588, 0.267, 0.4]}, pose: [0.140, -1.127]}
  - {shape: {box: [0.588, 1.267, 0.4]}, pose: [0.140, -0.004]}
  - {shape: {box: [1.645, 0.100, 0.4]}, pose: [-1.601, 0.580]}
  - {shape: {box: [0.155, 0.100, 0.4]}, pose: [-0.232, 0.580]}
  - {shape: {box: [0.585, 0.100, 0.4]}, pose: [0.727, 0.580]}
  - {shape: {box: [0.935, 0.100, 0.4]}, pose: [1.956, 0.580]}
