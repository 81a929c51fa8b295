# doorways_test_036: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000036: agent_radius=0.220 doors=2 doorway=0.590 room=1.880x2.470
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_036
bounds: [-2.920, -1.235, 2.920, 1.235]
robot: robots/disc_agent_r220.urdf
agent_start: [2.350, -0.759]
object: {name: target, shape: {cylinder: [0.152, 0.200]}, start: [2.374, 0.741]}
goal: {center: [-2.401, -0.164], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.848, 0.4]}, pose: [0.990, 0.811]}
  - {shape: {box: [0.100, 1.032, 0.4]}, pose: [0.990, -0.719]}
  - {shape: {box: [0.100, 0.671, 0.4]}, pose: [-0.990, 0.900]}
  - {shape: {box: [0.100, 1.209, 0.4]}, pose: [-0.990, -0.630]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.790, 0.200]}, start: [0.860, 0.092]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.530, 0.200]}, start: [-0.990, 0.269]}   # bar
