# doorways_test_012: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000012: agent_radius=0.230 doors=2 doorway=0.618 room=1.920x2.538
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_012
bounds: [-2.980, -1.269, 2.980, 1.269]
robot: robots/disc_agent_r230.urdf
agent_start: [2.413, -0.905]
object: {name: target, shape: {cylinder: [0.157, 0.200]}, start: [2.390, 0.057]}
goal: {center: [-1.565, 0.817], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.098, 0.4]}, pose: [1.010, 0.720]}
  - {shape: {box: [0.100, 0.822, 0.4]}, pose: [1.010, -0.858]}
  - {shape: {box: [0.100, 1.268, 0.4]}, pose: [-1.010, 0.635]}
  - {shape: {box: [0.100, 0.652, 0.4]}, pose: [-1.010, -0.943]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.558, 0.200]}, start: [1.010, -0.138]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.558, 0.200]}, start: [-1.010, -0.308]}   # bar
