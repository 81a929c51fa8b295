# doorways_test2_008: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000008: agent_radius=0.130 doors=6 doorway=0.393 room=1.520x1.913
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_008
bounds: [-5.620, -0.957, 5.620, 0.957]
robot: robots/disc_agent_r130.urdf
agent_start: [-5.088, -0.471]
object: {name: target, shape: {cylinder: [0.121, 0.200]}, start: [-5.135, -0.010]}
goal: {center: [5.128, 0.332], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.939, 0.4]}, pose: [-4.050, 0.487]}
  - {shape: {box: [0.100, 0.581, 0.4]}, pose: [-4.050, -0.666]}
  - {shape: {box: [0.100, 0.430, 0.4]}, pose: [-2.430, 0.741]}
  - {shape: {box: [0.100, 1.090, 0.4]}, pose: [-2.430, -0.412]}
  - {shape: {box: [0.100, 0.389, 0.4]}, pose: [-0.810, 0.762]}
  - {shape: {box: [0.100, 1.131, 0.4]}, pose: [-0.810, -0.391]}
  - {shape: {box: [0.100, 0.405, 0.4]}, pose: [0.810, 0.754]}
  - {shape: {box: [0.100, 1.115, 0.4]}, pose: [0.810, -0.399]}
  - {shape: {box: [0.100, 0.416, 0.4]}, pose: [2.430, 0.748]}
  - {shape: {box: [0.100, 1.103, 0.4]}, pose: [2.430, -0.405]}
  - {shape: {box: [0.100, 0.373, 0.4]}, pose: [4.050, 0.770]}
  - {shape: {box: [0.100, 1.147, 0.4]}, pose: [4.050, -0.383]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.593, 0.200]}, start: [-4.180, -0.179]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.593, 0.200]}, start: [-2.300, 0.330]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.333, 0.200]}, start: [-0.810, 0.370]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.333, 0.200]}, start: [0.810, 0.354]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.593, 0.200]}, start: [2.300, 0.344]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.593, 0.200]}, start: [3.920, 0.386]}   # bar
