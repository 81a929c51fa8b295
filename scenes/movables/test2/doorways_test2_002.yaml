# doorways_test2_002: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000002: agent_radius=0.110 doors=2 doorway=0.348 room=1.440x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_002
bounds: [-2.260, -0.900, 2.260, 0.900]
robot: robots/disc_agent_r110.urdf
agent_start: [1.741, -0.306]
object: {name: target, shape: {box: [0.171, 0.171, 0.200]}, start: [1.860, 0.141]}
goal: {center: [-1.412, 0.260], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.790, 0.4]}, pose: [0.770, -0.505]}
  - {shape: {box: [0.100, 0.662, 0.4]}, pose: [0.770, 0.569]}
  - {shape: {box: [0.100, 0.950, 0.4]}, pose: [-0.770, -0.425]}
  - {shape: {box: [0.100, 0.502, 0.4]}, pose: [-0.770, 0.649]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.548, 0.200]}, start: [0.900, 0.064]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.548, 0.200]}, start: [-0.900, 0.224]}   # bar
