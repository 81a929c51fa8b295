# doorways_test_004: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000004: agent_radius=0.120 doors=4 doorway=0.344 room=1.480x1.824
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_004
bounds: [-3.900, -0.912, 3.900, 0.912]
robot: robots/disc_agent_r120.urdf
agent_start: [3.356, -0.585]
object: {name: target, shape: {box: [0.169, 0.169, 0.200]}, start: [3.450, 0.033]}
goal: {center: [-3.296, 0.017], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.598, 0.4]}, pose: [2.370, 0.613]}
  - {shape: {box: [0.100, 0.882, 0.4]}, pose: [2.370, -0.471]}
  - {shape: {box: [0.100, 0.877, 0.4]}, pose: [0.790, 0.473]}
  - {shape: {box: [0.100, 0.603, 0.4]}, pose: [0.790, -0.610]}
  - {shape: {box: [0.100, 0.561, 0.4]}, pose: [-0.790, 0.632]}
  - {shape: {box: [0.100, 0.919, 0.4]}, pose: [-0.790, -0.453]}
  - {shape: {box: [0.100, 0.808, 0.4]}, pose: [-2.370, 0.508]}
  - {shape: {box: [0.100, 0.672, 0.4]}, pose: [-2.370, -0.576]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.544, 0.200]}, start: [2.240, 0.142]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.284, 0.200]}, start: [0.790, -0.137]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.284, 0.200]}, start: [-0.790, 0.179]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.544, 0.200]}, start: [-2.500, -0.068]}   # bar
