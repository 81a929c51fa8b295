# doorways_test2_023: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000023: agent_radius=0.200 doors=1 doorway=0.552 room=1.800x2.352
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_023
bounds: [-1.850, -1.176, 1.850, 1.176]
robot: robots/disc_agent_r200.urdf
agent_start: [1.362, 0.448]
object: {name: target, shape: {box: [0.382, 0.382, 0.200]}, start: [1.248, -0.648]}
goal: {center: [-1.399, -0.332], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.762, 0.4]}, pose: [0.000, 0.795]}
  - {shape: {box: [0.100, 1.038, 0.4]}, pose: [0.000, -0.657]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.492, 0.200]}, start: [0.000, 0.138]}   # bar
