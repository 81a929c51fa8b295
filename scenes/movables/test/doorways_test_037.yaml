# doorways_test_037: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000037: agent_radius=0.150 doors=1 doorway=0.434 room=1.600x2.034
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_037
bounds: [-1.650, -1.017, 1.650, 1.017]
robot: robots/disc_agent_r150.urdf
agent_start: [1.182, -0.067]
object: {name: target, shape: {box: [0.232, 0.232, 0.200]}, start: [1.161, -0.627]}
goal: {center: [-1.139, -0.047], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.026, 0.4]}, pose: [-0.000, 0.504]}
  - {shape: {box: [0.100, 0.574, 0.4]}, pose: [-0.000, -0.730]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.374, 0.200]}, start: [0.000, -0.226]}   # bar
