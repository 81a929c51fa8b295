# doorways_test_019: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000019: agent_radius=0.130 doors=5 doorway=0.380 room=1.520x1.900
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_019
bounds: [-4.810, -0.950, 4.810, 0.950]
robot: robots/disc_agent_r130.urdf
agent_start: [4.393, -0.313]
object: {name: target, shape: {box: [0.212, 0.212, 0.200]}, start: [4.346, 0.690]}
goal: {center: [-4.074, -0.025], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.531, 0.4]}, pose: [3.240, -0.685]}
  - {shape: {box: [0.100, 0.989, 0.4]}, pose: [3.240, 0.456]}
  - {shape: {box: [0.100, 1.075, 0.4]}, pose: [1.620, -0.413]}
  - {shape: {box: [0.100, 0.445, 0.4]}, pose: [1.620, 0.727]}
  - {shape: {box: [0.100, 0.915, 0.4]}, pose: [0.000, -0.492]}
  - {shape: {box: [0.100, 0.605, 0.4]}, pose: [0.000, 0.648]}
  - {shape: {box: [0.100, 0.794, 0.4]}, pose: [-1.620, -0.553]}
  - {shape: {box: [0.100, 0.726, 0.4]}, pose: [-1.620, 0.587]}
  - {shape: {box: [0.100, 0.930, 0.4]}, pose: [-3.240, -0.485]}
  - {shape: {box: [0.100, 0.590, 0.4]}, pose: [-3.240, 0.655]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.580, 0.200]}, start: [3.370, -0.229]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.580, 0.200]}, start: [1.490, 0.315]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.580, 0.200]}, start: [-0.130, 0.155]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.580, 0.200]}, start: [-1.490, 0.034]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.580, 0.200]}, start: [-3.110, 0.170]}   # bar
