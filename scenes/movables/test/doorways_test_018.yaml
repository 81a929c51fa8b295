# doorways_test_018: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000018: agent_radius=0.190 doors=1 doorway=0.534 room=1.760x2.294
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_018
bounds: [-1.810, -1.147, 1.810, 1.147]
robot: robots/disc_agent_r190.urdf
agent_start: [1.197, -0.501]
object: {name: target, shape: {cylinder: [0.135, 0.200]}, start: [1.212, 0.095]}
goal: {center: [-0.894, 0.185], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.673, 0.4]}, pose: [0.000, -0.811]}
  - {shape: {box: [0.100, 1.087, 0.4]}, pose: [0.000, 0.603]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.734, 0.200]}, start: [0.130, -0.207]}   # bar
