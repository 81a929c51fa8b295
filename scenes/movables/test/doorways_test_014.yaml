# doorways_test_014: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000014: agent_radius=0.130 doors=5 doorway=0.419 room=1.520x1.939
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_014
bounds: [-4.810, -0.970, 4.810, 0.970]
robot: robots/disc_agent_r130.urdf
agent_start: [4.409, -0.555]
object: {name: target, shape: {cylinder: [0.093, 0.200]}, start: [4.403, 0.178]}
goal: {center: [-3.900, 0.180], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.553, 0.4]}, pose: [3.240, 0.693]}
  - {shape: {box: [0.100, 0.967, 0.4]}, pose: [3.240, -0.486]}
  - {shape: {box: [0.100, 0.905, 0.4]}, pose: [1.620, 0.517]}
  - {shape: {box: [0.100, 0.615, 0.4]}, pose: [1.620, -0.662]}
  - {shape: {box: [0.100, 0.845, 0.4]}, pose: [0.000, 0.547]}
  - {shape: {box: [0.100, 0.675, 0.4]}, pose: [0.000, -0.632]}
  - {shape: {box: [0.100, 0.803, 0.4]}, pose: [-1.620, 0.568]}
  - {shape: {box: [0.100, 0.717, 0.4]}, pose: [-1.620, -0.611]}
  - {shape: {box: [0.100, 1.101, 0.4]}, pose: [-3.240, 0.419]}
  - {shape: {box: [0.100, 0.419, 0.4]}, pose: [-3.240, -0.760]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.619, 0.200]}, start: [3.110, 0.207]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.619, 0.200]}, start: [1.490, -0.145]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.619, 0.200]}, start: [0.130, -0.085]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.359, 0.200]}, start: [-1.620, -0.043]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.359, 0.200]}, start: [-3.240, -0.341]}   # bar
