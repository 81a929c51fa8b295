# doorways_test2_025: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000025: agent_radius=0.130 doors=2 doorway=0.389 room=1.520x1.909
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_025
bounds: [-2.380, -0.955, 2.380, 0.955]
robot: robots/disc_agent_r130.urdf
agent_start: [1.948, 0.703]
object: {name: target, shape: {box: [0.217, 0.217, 0.200]}, start: [1.966, -0.546]}
goal: {center: [-1.774, -0.082], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.936, 0.4]}, pose: [0.810, 0.486]}
  - {shape: {box: [0.100, 0.584, 0.4]}, pose: [0.810, -0.663]}
  - {shape: {box: [0.100, 0.892, 0.4]}, pose: [-0.810, 0.509]}
  - {shape: {box: [0.100, 0.629, 0.4]}, pose: [-0.810, -0.640]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.329, 0.200]}, start: [0.810, -0.177]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.589, 0.200]}, start: [-0.680, -0.132]}   # bar
