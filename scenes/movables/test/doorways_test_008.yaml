# doorways_test_008: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000008: agent_radius=0.180 doors=6 doorway=0.474 room=1.720x2.194
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_008
bounds: [-6.320, -1.097, 6.320, 1.097]
robot: robots/disc_agent_r180.urdf
agent_start: [5.812, 0.222]
object: {name: target, shape: {cylinder: [0.160, 0.200]}, start: [5.831, -0.777]}
goal: {center: [-5.798, 0.536], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.148, 0.4]}, pose: [4.550, -0.523]}
  - {shape: {box: [0.100, 0.572, 0.4]}, pose: [4.550, 0.811]}
  - {shape: {box: [0.100, 0.855, 0.4]}, pose: [2.730, -0.670]}
  - {shape: {box: [0.100, 0.865, 0.4]}, pose: [2.730, 0.665]}
  - {shape: {box: [0.100, 1.036, 0.4]}, pose: [0.910, -0.579]}
  - {shape: {box: [0.100, 0.684, 0.4]}, pose: [0.910, 0.755]}
  - {shape: {box: [0.100, 0.743, 0.4]}, pose: [-0.910, -0.726]}
  - {shape: {box: [0.100, 0.977, 0.4]}, pose: [-0.910, 0.609]}
  - {shape: {box: [0.100, 1.118, 0.4]}, pose: [-2.730, -0.538]}
  - {shape: {box: [0.100, 0.602, 0.4]}, pose: [-2.730, 0.796]}
  - {shape: {box: [0.100, 0.943, 0.4]}, pose: [-4.550, -0.626]}
  - {shape: {box: [0.100, 0.777, 0.4]}, pose: [-4.550, 0.708]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.674, 0.200]}, start: [4.420, 0.288]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.414, 0.200]}, start: [2.730, -0.005]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.414, 0.200]}, start: [0.910, 0.176]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.414, 0.200]}, start: [-0.910, -0.117]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.674, 0.200]}, start: [-2.860, 0.258]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.674, 0.200]}, start: [-4.680, 0.083]}   # bar
