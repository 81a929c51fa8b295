# doorways_test2_001: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000001: agent_radius=0.130 doors=6 doorway=0.402 room=1.520x1.922
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_001
bounds: [-5.620, -0.961, 5.620, 0.961]
robot: robots/disc_agent_r130.urdf
agent_start: [5.137, 0.697]
object: {name: target, shape: {cylinder: [0.127, 0.200]}, start: [5.123, -0.673]}
goal: {center: [-5.145, 0.202], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.458, 0.4]}, pose: [4.050, -0.732]}
  - {shape: {box: [0.100, 1.062, 0.4]}, pose: [4.050, 0.430]}
  - {shape: {box: [0.100, 0.945, 0.4]}, pose: [2.430, -0.489]}
  - {shape: {box: [0.100, 0.575, 0.4]}, pose: [2.430, 0.674]}
  - {shape: {box: [0.100, 0.437, 0.4]}, pose: [0.810, -0.742]}
  - {shape: {box: [0.100, 1.083, 0.4]}, pose: [0.810, 0.420]}
  - {shape: {box: [0.100, 0.770, 0.4]}, pose: [-0.810, -0.576]}
  - {shape: {box: [0.100, 0.750, 0.4]}, pose: [-0.810, 0.586]}
  - {shape: {box: [0.100, 1.130, 0.4]}, pose: [-2.430, -0.396]}
  - {shape: {box: [0.100, 0.390, 0.4]}, pose: [-2.430, 0.766]}
  - {shape: {box: [0.100, 1.061, 0.4]}, pose: [-4.050, -0.431]}
  - {shape: {box: [0.100, 0.459, 0.4]}, pose: [-4.050, 0.731]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.602, 0.200]}, start: [3.920, -0.302]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.602, 0.200]}, start: [2.560, 0.185]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.602, 0.200]}, start: [0.940, -0.323]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.602, 0.200]}, start: [-0.940, 0.010]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.602, 0.200]}, start: [-2.560, 0.370]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.342, 0.200]}, start: [-4.050, 0.301]}   # bar
