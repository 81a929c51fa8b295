# doorways_test_027: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000027: agent_radius=0.180 doors=2 doorway=0.504 room=1.720x2.224
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_027
bounds: [-2.680, -1.112, 2.680, 1.112]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.116, -0.654]
object: {name: target, shape: {cylinder: [0.128, 0.200]}, start: [-2.151, 0.329]}
goal: {center: [1.733, 0.201], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.355, 0.4]}, pose: [-0.910, 0.934]}
  - {shape: {box: [0.100, 1.365, 0.4]}, pose: [-0.910, -0.430]}
  - {shape: {box: [0.100, 1.352, 0.4]}, pose: [0.910, 0.436]}
  - {shape: {box: [0.100, 0.368, 0.4]}, pose: [0.910, -0.928]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.444, 0.200]}, start: [-0.910, 0.505]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.704, 0.200]}, start: [0.780, -0.492]}   # bar
