# doorways_test2_039: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000039: agent_radius=0.120 doors=6 doorway=0.354 room=1.480x1.834
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_039
bounds: [-5.480, -0.917, 5.480, 0.917]
robot: robots/disc_agent_r120.urdf
agent_start: [4.952, -0.487]
object: {name: target, shape: {box: [0.177, 0.177, 0.200]}, start: [4.931, 0.063]}
goal: {center: [-4.540, 0.138], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.931, 0.4]}, pose: [3.950, 0.452]}
  - {shape: {box: [0.100, 0.549, 0.4]}, pose: [3.950, -0.643]}
  - {shape: {box: [0.100, 0.975, 0.4]}, pose: [2.370, 0.430]}
  - {shape: {box: [0.100, 0.505, 0.4]}, pose: [2.370, -0.665]}
  - {shape: {box: [0.100, 0.978, 0.4]}, pose: [0.790, 0.428]}
  - {shape: {box: [0.100, 0.502, 0.4]}, pose: [0.790, -0.666]}
  - {shape: {box: [0.100, 0.933, 0.4]}, pose: [-0.790, 0.451]}
  - {shape: {box: [0.100, 0.547, 0.4]}, pose: [-0.790, -0.644]}
  - {shape: {box: [0.100, 1.111, 0.4]}, pose: [-2.370, 0.362]}
  - {shape: {box: [0.100, 0.369, 0.4]}, pose: [-2.370, -0.733]}
  - {shape: {box: [0.100, 0.721, 0.4]}, pose: [-3.950, 0.557]}
  - {shape: {box: [0.100, 0.759, 0.4]}, pose: [-3.950, -0.537]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.294, 0.200]}, start: [3.950, -0.191]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.554, 0.200]}, start: [2.500, -0.235]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.294, 0.200]}, start: [0.790, -0.238]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.554, 0.200]}, start: [-0.920, -0.193]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.554, 0.200]}, start: [-2.240, -0.371]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.554, 0.200]}, start: [-3.820, 0.019]}   # bar
