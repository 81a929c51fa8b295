# slot_test2_033: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000033: agent_radius=0.110 shape=stick aspect=5 object=0.459x0.092 walls=2 clearance=0.024 gap=0.268 slot=0.152 wall_thickness=0.159
name: slot_test2_033
bounds: [-2.389, -1.035, 2.389, 1.035]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.416, -0.427]
object:
  shape: {box: [0.459, 0.092, 0.200]}
  start: [-1.527, -0.656]
goal: {center: [1.918, -0.134], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.159, 1.015, 0.4]}, pose: [-0.619, -0.528]}
  - {shape: {box: [0.159, 0.383, 0.4]}, pose: [-0.619, 0.323]}
  - {shape: {box: [0.159, 0.468, 0.4]}, pose: [1.010, -0.801]}
  - {shape: {box: [0.159, 0.930, 0.4]}, pose: [1.010, 0.050]}
  - {shape: {box: [0.970, 0.100, 0.4]}, pose: [-1.904, 0.465]}
  - {shape: {box: [0.452, 0.100, 0.4]}, pose: [-0.925, 0.465]}
  - {shape: {box: [0.403, 0.100, 0.4]}, pose: [-0.338, 0.465]}
  - {shape: {box: [0.799, 0.100, 0.4]}, pose: [0.530, 0.465]}
  - {shape: {box: [0.624, 0.100, 0.4]}, pose: [1.401, 0.465]}
  - {shape: {box: [0.408, 0.100, 0.4]}, pose: [2.185, 0.465]}
