# slot_test2_043: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000043: agent_radius=0.120 shape=stick aspect=3 object=0.411x0.137 walls=3 clearance=0.035 gap=0.310 slot=0.197 wall_thickness=0.111
name: slot_test2_043
bounds: [-3.021, -0.955, 3.021, 0.955]
robot: robots/disc_agent_r120.urdf
agent_start: [-2.647, -0.088]
object:
  shape: {box: [0.411, 0.137, 0.200]}
  start: [-2.220, -0.653]
goal: {center: [1.876, -0.226], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.111, 0.850, 0.4]}, pose: [-1.656, -0.530]}
  - {shape: {box: [0.111, 0.373, 0.4]}, pose: [-1.656, 0.279]}
  - {shape: {box: [0.111, 0.413, 0.4]}, pose: [0.015, -0.748]}
  - {shape: {box: [0.111, 0.810, 0.4]}, pose: [0.015, 0.060]}
  - {shape: {box: [0.111, 0.139, 0.4]}, pose: [1.356, -0.885]}
  - {shape: {box: [0.111, 1.084, 0.4]}, pose: [1.356, -0.077]}
  - {shape: {box: [0.510, 0.100, 0.4]}, pose: [-2.766, 0.415]}
  - {shape: {box: [0.490, 0.100, 0.4]}, pose: [-1.956, 0.415]}
  - {shape: {box: [1.001, 0.100, 0.4]}, pose: [-1.100, 0.415]}
  - {shape: {box: [0.249, 0.100, 0.4]}, pose: [-0.165, 0.415]}
  - {shape: {box: [0.832, 0.100, 0.4]}, pose: [0.487, 0.415]}
  - {shape: {box: [0.088, 0.100, 0.4]}, pose: [1.256, 0.415]}
  - {shape: {box: [0.571, 0.100, 0.4]}, pose: [1.697, 0.415]}
  - {shape: {box: [0.729, 0.100, 0.4]}, pose: [2.657, 0.415]}
