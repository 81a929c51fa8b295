# doorways_test_003: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000003: agent_radius=0.190 doors=4 doorway=0.488 room=1.760x2.248
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_003
bounds: [-4.600, -1.124, 4.600, 1.124]
robot: robots/disc_agent_r190.urdf
agent_start: [-4.012, 0.722]
object: {name: target, shape: {box: [0.244, 0.244, 0.200]}, start: [-4.076, -0.169]}
goal: {center: [3.543, 0.584], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.339, 0.4]}, pose: [-2.790, 0.455]}
  - {shape: {box: [0.100, 0.421, 0.4]}, pose: [-2.790, -0.914]}
  - {shape: {box: [0.100, 1.054, 0.4]}, pose: [-0.930, 0.597]}
  - {shape: {box: [0.100, 0.706, 0.4]}, pose: [-0.930, -0.771]}
  - {shape: {box: [0.100, 0.833, 0.4]}, pose: [0.930, 0.708]}
  - {shape: {box: [0.100, 0.927, 0.4]}, pose: [0.930, -0.660]}
  - {shape: {box: [0.100, 0.629, 0.4]}, pose: [2.790, 0.810]}
  - {shape: {box: [0.100, 1.131, 0.4]}, pose: [2.790, -0.559]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.688, 0.200]}, start: [-2.660, -0.459]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.688, 0.200]}, start: [-0.800, -0.174]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.688, 0.200]}, start: [0.800, 0.047]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.428, 0.200]}, start: [2.790, 0.251]}   # bar
