# doorways_test2_015: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000015: agent_radius=0.140 doors=1 doorway=0.408 room=1.560x1.968
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_015
bounds: [-1.610, -0.984, 1.610, 0.984]
robot: robots/disc_agent_r140.urdf
agent_start: [1.064, 0.130]
object: {name: target, shape: {box: [0.234, 0.234, 0.200]}, start: [1.086, -0.551]}
goal: {center: [-0.930, 0.399], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.848, 0.4]}, pose: [0.000, -0.560]}
  - {shape: {box: [0.100, 0.712, 0.4]}, pose: [0.000, 0.628]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.608, 0.200]}, start: [-0.130, 0.068]}   # bar
