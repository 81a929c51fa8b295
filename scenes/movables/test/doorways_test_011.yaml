# doorways_test_011: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000011: agent_radius=0.110 doors=2 doorway=0.358 room=1.440x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_011
bounds: [-2.260, -0.900, 2.260, 0.900]
robot: robots/disc_agent_r110.urdf
agent_start: [1.747, 0.224]
object: {name: target, shape: {box: [0.226, 0.226, 0.200]}, start: [1.781, 0.594]}
goal: {center: [-1.404, 0.084], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.603, 0.4]}, pose: [0.770, 0.598]}
  - {shape: {box: [0.100, 0.839, 0.4]}, pose: [0.770, -0.481]}
  - {shape: {box: [0.100, 0.493, 0.4]}, pose: [-0.770, 0.654]}
  - {shape: {box: [0.100, 0.949, 0.4]}, pose: [-0.770, -0.425]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.558, 0.200]}, start: [0.900, 0.118]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.558, 0.200]}, start: [-0.900, 0.228]}   # bar
