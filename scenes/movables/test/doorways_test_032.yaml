# doorways_test_032: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000032: agent_radius=0.160 doors=1 doorway=0.459 room=1.640x2.099
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_032
bounds: [-1.690, -1.050, 1.690, 1.050]
robot: robots/disc_agent_r160.urdf
agent_start: [1.151, -0.342]
object: {name: target, shape: {cylinder: [0.128, 0.200]}, start: [1.184, 0.575]}
goal: {center: [-1.223, 0.450], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.782, 0.4]}, pose: [0.000, -0.658]}
  - {shape: {box: [0.100, 0.858, 0.4]}, pose: [0.000, 0.621]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.659, 0.200]}, start: [-0.130, -0.038]}   # bar
