# doorways_test_031: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000031: agent_radius=0.200 doors=4 doorway=0.525 room=1.800x2.325
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_031
bounds: [-4.700, -1.163, 4.700, 1.163]
robot: robots/disc_agent_r200.urdf
agent_start: [-4.115, -0.600]
object: {name: target, shape: {cylinder: [0.118, 0.200]}, start: [-4.210, -0.101]}
goal: {center: [3.683, -0.124], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.591, 0.4]}, pose: [-2.850, -0.867]}
  - {shape: {box: [0.100, 1.209, 0.4]}, pose: [-2.850, 0.558]}
  - {shape: {box: [0.100, 0.673, 0.4]}, pose: [-0.950, -0.826]}
  - {shape: {box: [0.100, 1.128, 0.4]}, pose: [-0.950, 0.599]}
  - {shape: {box: [0.100, 0.633, 0.4]}, pose: [0.950, -0.846]}
  - {shape: {box: [0.100, 1.168, 0.4]}, pose: [0.950, 0.579]}
  - {shape: {box: [0.100, 0.855, 0.4]}, pose: [2.850, -0.735]}
  - {shape: {box: [0.100, 0.946, 0.4]}, pose: [2.850, 0.690]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.725, 0.200]}, start: [-2.980, -0.309]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.465, 0.200]}, start: [-0.950, -0.228]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.725, 0.200]}, start: [0.820, -0.268]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.725, 0.200]}, start: [2.720, -0.046]}   # bar
