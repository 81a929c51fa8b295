# doorways_test2_009: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000009: agent_radius=0.110 doors=1 doorway=0.324 room=1.440x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_009
bounds: [-1.490, -0.900, 1.490, 0.900]
robot: robots/disc_agent_r110.urdf
agent_start: [0.966, -0.140]
object: {name: target, shape: {cylinder: [0.075, 0.200]}, start: [0.994, 0.577]}
goal: {center: [-0.976, -0.037], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.956, 0.4]}, pose: [0.000, 0.422]}
  - {shape: {box: [0.100, 0.520, 0.4]}, pose: [0.000, -0.640]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.524, 0.200]}, start: [-0.130, -0.218]}   # bar
