# doorways_test2_021: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000021: agent_radius=0.230 doors=1 doorway=0.567 room=1.920x2.487
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_021
bounds: [-1.970, -1.244, 1.970, 1.244]
robot: robots/disc_agent_r230.urdf
agent_start: [1.434, 0.609]
object: {name: target, shape: {box: [0.286, 0.286, 0.200]}, start: [1.450, -0.501]}
goal: {center: [-1.176, -0.371], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.438, 0.4]}, pose: [0.000, -0.524]}
  - {shape: {box: [0.100, 0.482, 0.4]}, pose: [0.000, 1.003]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.507, 0.200]}, start: [0.000, 0.478]}   # bar
