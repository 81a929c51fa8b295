# doorways_test2_017: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000017: agent_radius=0.130 doors=2 doorway=0.415 room=1.520x1.935
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_017
bounds: [-2.380, -0.968, 2.380, 0.968]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.835, -0.216]
object: {name: target, shape: {box: [0.192, 0.192, 0.200]}, start: [-1.894, 0.504]}
goal: {center: [1.787, 0.424], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.422, 0.4]}, pose: [-0.810, 0.756]}
  - {shape: {box: [0.100, 1.098, 0.4]}, pose: [-0.810, -0.419]}
  - {shape: {box: [0.100, 0.409, 0.4]}, pose: [0.810, 0.763]}
  - {shape: {box: [0.100, 1.111, 0.4]}, pose: [0.810, -0.412]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.615, 0.200]}, start: [-0.680, 0.338]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.355, 0.200]}, start: [0.810, 0.351]}   # bar
