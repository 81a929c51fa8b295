# doorways_test_022: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000022: agent_radius=0.240 doors=5 doorway=0.608 room=1.960x2.568
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_022
bounds: [-6.130, -1.284, 6.130, 1.284]
robot: robots/disc_agent_r240.urdf
agent_start: [5.528, 0.608]
object: {name: target, shape: {cylinder: [0.195, 0.200]}, start: [5.560, -0.271]}
goal: {center: [-4.669, 0.004], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.605, 0.4]}, pose: [4.120, -0.482]}
  - {shape: {box: [0.100, 0.355, 0.4]}, pose: [4.120, 1.107]}
  - {shape: {box: [0.100, 1.447, 0.4]}, pose: [2.060, -0.561]}
  - {shape: {box: [0.100, 0.513, 0.4]}, pose: [2.060, 1.027]}
  - {shape: {box: [0.100, 1.477, 0.4]}, pose: [0.000, -0.546]}
  - {shape: {box: [0.100, 0.483, 0.4]}, pose: [0.000, 1.043]}
  - {shape: {box: [0.100, 1.036, 0.4]}, pose: [-2.060, -0.766]}
  - {shape: {box: [0.100, 0.924, 0.4]}, pose: [-2.060, 0.822]}
  - {shape: {box: [0.100, 0.689, 0.4]}, pose: [-4.120, -0.940]}
  - {shape: {box: [0.100, 1.271, 0.4]}, pose: [-4.120, 0.649]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.808, 0.200]}, start: [4.250, 0.625]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.808, 0.200]}, start: [2.190, 0.467]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.808, 0.200]}, start: [-0.130, 0.497]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.548, 0.200]}, start: [-2.060, 0.056]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.808, 0.200]}, start: [-4.250, -0.291]}   # bar
