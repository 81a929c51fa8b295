# doorways_test2_007: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000007: agent_radius=0.160 doors=6 doorway=0.427 room=1.640x2.067
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_007
bounds: [-6.040, -1.034, 6.040, 1.034]
robot: robots/disc_agent_r160.urdf
agent_start: [-5.556, 0.271]
object: {name: target, shape: {cylinder: [0.146, 0.200]}, start: [-5.501, -0.674]}
goal: {center: [5.348, 0.010], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.753, 0.4]}, pose: [-4.350, 0.657]}
  - {shape: {box: [0.100, 0.887, 0.4]}, pose: [-4.350, -0.590]}
  - {shape: {box: [0.100, 0.536, 0.4]}, pose: [-2.610, 0.765]}
  - {shape: {box: [0.100, 1.104, 0.4]}, pose: [-2.610, -0.482]}
  - {shape: {box: [0.100, 0.619, 0.4]}, pose: [-0.870, 0.724]}
  - {shape: {box: [0.100, 1.021, 0.4]}, pose: [-0.870, -0.523]}
  - {shape: {box: [0.100, 0.664, 0.4]}, pose: [0.870, 0.701]}
  - {shape: {box: [0.100, 0.976, 0.4]}, pose: [0.870, -0.546]}
  - {shape: {box: [0.100, 0.968, 0.4]}, pose: [2.610, 0.549]}
  - {shape: {box: [0.100, 0.672, 0.4]}, pose: [2.610, -0.698]}
  - {shape: {box: [0.100, 0.420, 0.4]}, pose: [4.350, 0.823]}
  - {shape: {box: [0.100, 1.220, 0.4]}, pose: [4.350, -0.424]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.367, 0.200]}, start: [-4.350, 0.067]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.367, 0.200]}, start: [-2.610, 0.284]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.367, 0.200]}, start: [-0.870, 0.201]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.627, 0.200]}, start: [1.000, 0.155]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.367, 0.200]}, start: [2.610, -0.148]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.367, 0.200]}, start: [4.350, 0.400]}   # bar
