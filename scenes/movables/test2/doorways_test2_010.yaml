# doorways_test2_010: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000010: agent_radius=0.110 doors=6 doorway=0.349 room=1.440x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_010
bounds: [-5.340, -0.900, 5.340, 0.900]
robot: robots/disc_agent_r110.urdf
agent_start: [-4.911, -0.275]
object: {name: target, shape: {cylinder: [0.073, 0.200]}, start: [-4.899, 0.044]}
goal: {center: [4.543, 0.100], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.912, 0.4]}, pose: [-3.850, -0.444]}
  - {shape: {box: [0.100, 0.540, 0.4]}, pose: [-3.850, 0.630]}
  - {shape: {box: [0.100, 0.475, 0.4]}, pose: [-2.310, -0.663]}
  - {shape: {box: [0.100, 0.977, 0.4]}, pose: [-2.310, 0.412]}
  - {shape: {box: [0.100, 0.467, 0.4]}, pose: [-0.770, -0.667]}
  - {shape: {box: [0.100, 0.985, 0.4]}, pose: [-0.770, 0.408]}
  - {shape: {box: [0.100, 0.697, 0.4]}, pose: [0.770, -0.552]}
  - {shape: {box: [0.100, 0.754, 0.4]}, pose: [0.770, 0.523]}
  - {shape: {box: [0.100, 1.079, 0.4]}, pose: [2.310, -0.361]}
  - {shape: {box: [0.100, 0.373, 0.4]}, pose: [2.310, 0.714]}
  - {shape: {box: [0.100, 1.030, 0.4]}, pose: [3.850, -0.385]}
  - {shape: {box: [0.100, 0.420, 0.4]}, pose: [3.850, 0.690]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.289, 0.200]}, start: [-3.850, 0.186]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.549, 0.200]}, start: [-2.440, -0.251]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.549, 0.200]}, start: [-0.900, -0.259]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.549, 0.200]}, start: [0.640, -0.029]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.289, 0.200]}, start: [2.310, 0.353]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.549, 0.200]}, start: [3.980, 0.305]}   # bar
