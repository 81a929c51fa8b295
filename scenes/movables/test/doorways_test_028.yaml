# doorways_test_028: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000028: agent_radius=0.110 doors=2 doorway=0.357 room=1.440x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_028
bounds: [-2.260, -0.900, 2.260, 0.900]
robot: robots/disc_agent_r110.urdf
agent_start: [1.727, -0.041]
object: {name: target, shape: {box: [0.173, 0.173, 0.200]}, start: [1.810, 0.578]}
goal: {center: [-1.397, 0.415], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.953, 0.4]}, pose: [0.770, 0.423]}
  - {shape: {box: [0.100, 0.490, 0.4]}, pose: [0.770, -0.655]}
  - {shape: {box: [0.100, 1.071, 0.4]}, pose: [-0.770, 0.364]}
  - {shape: {box: [0.100, 0.371, 0.4]}, pose: [-0.770, -0.714]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.297, 0.200]}, start: [0.770, -0.232]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.297, 0.200]}, start: [-0.770, -0.350]}   # bar
