# doorways_test_040: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000040: agent_radius=0.180 doors=1 doorway=0.467 room=1.720x2.187
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_040
bounds: [-1.770, -1.094, 1.770, 1.094]
robot: robots/disc_agent_r180.urdf
agent_start: [1.184, -0.658]
object: {name: target, shape: {cylinder: [0.111, 0.200]}, start: [1.316, 0.140]}
goal: {center: [-1.210, -0.417], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.815, 0.4]}, pose: [0.000, -0.686]}
  - {shape: {box: [0.100, 0.904, 0.4]}, pose: [0.000, 0.641]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.667, 0.200]}, start: [-0.130, -0.044]}   # bar
