# doorways_test_033: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000033: agent_radius=0.130 doors=1 doorway=0.395 room=1.520x1.915
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_033
bounds: [-1.570, -0.958, 1.570, 0.958]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.160, -0.087]
object: {name: target, shape: {cylinder: [0.103, 0.200]}, start: [-1.154, -0.678]}
goal: {center: [1.043, -0.216], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.891, 0.4]}, pose: [0.000, 0.512]}
  - {shape: {box: [0.100, 0.629, 0.4]}, pose: [0.000, -0.643]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.335, 0.200]}, start: [0.000, -0.131]}   # bar
