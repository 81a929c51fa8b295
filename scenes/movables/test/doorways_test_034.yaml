# doorways_test_034: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000034: agent_radius=0.110 doors=1 doorway=0.357 room=1.440x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_034
bounds: [-1.490, -0.900, 1.490, 0.900]
robot: robots/disc_agent_r110.urdf
agent_start: [1.080, 0.169]
object: {name: target, shape: {cylinder: [0.076, 0.200]}, start: [1.006, -0.171]}
goal: {center: [-0.917, -0.172], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.896, 0.4]}, pose: [0.000, -0.452]}
  - {shape: {box: [0.100, 0.548, 0.4]}, pose: [0.000, 0.626]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.557, 0.200]}, start: [-0.130, 0.174]}   # bar
