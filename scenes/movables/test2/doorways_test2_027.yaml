# doorways_test2_027: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000027: agent_radius=0.230 doors=1 doorway=0.606 room=1.920x2.526
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_027
bounds: [-1.970, -1.263, 1.970, 1.263]
robot: robots/disc_agent_r230.urdf
agent_start: [1.444, -0.815]
object: {name: target, shape: {box: [0.410, 0.410, 0.200]}, start: [1.373, 0.314]}
goal: {center: [-0.932, -0.514], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.517, 0.4]}, pose: [0.000, -0.504]}
  - {shape: {box: [0.100, 0.403, 0.4]}, pose: [0.000, 1.062]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.546, 0.200]}, start: [0.000, 0.557]}   # bar
