# doorways_test2_037: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000037: agent_radius=0.130 doors=1 doorway=0.418 room=1.520x1.938
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_037
bounds: [-1.570, -0.969, 1.570, 0.969]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.029, 0.257]
object: {name: target, shape: {cylinder: [0.116, 0.200]}, start: [-1.077, -0.576]}
goal: {center: [1.060, -0.014], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.393, 0.4]}, pose: [0.000, 0.772]}
  - {shape: {box: [0.100, 1.127, 0.4]}, pose: [0.000, -0.405]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.618, 0.200]}, start: [-0.130, 0.367]}   # bar
