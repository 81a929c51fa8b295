# doorways_test2_031: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000031: agent_radius=0.250 doors=6 doorway=0.637 room=2.000x2.637
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_031
bounds: [-7.300, -1.319, 7.300, 1.319]
robot: robots/disc_agent_r250.urdf
agent_start: [6.758, 0.050]
object: {name: target, shape: {cylinder: [0.163, 0.200]}, start: [6.668, -0.899]}
goal: {center: [-6.724, -0.105], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.218, 0.4]}, pose: [5.250, -0.709]}
  - {shape: {box: [0.100, 0.782, 0.4]}, pose: [5.250, 0.928]}
  - {shape: {box: [0.100, 0.391, 0.4]}, pose: [3.150, -1.123]}
  - {shape: {box: [0.100, 1.609, 0.4]}, pose: [3.150, 0.514]}
  - {shape: {box: [0.100, 1.268, 0.4]}, pose: [1.050, -0.685]}
  - {shape: {box: [0.100, 0.732, 0.4]}, pose: [1.050, 0.952]}
  - {shape: {box: [0.100, 0.448, 0.4]}, pose: [-1.050, -1.095]}
  - {shape: {box: [0.100, 1.552, 0.4]}, pose: [-1.050, 0.542]}
  - {shape: {box: [0.100, 0.815, 0.4]}, pose: [-3.150, -0.911]}
  - {shape: {box: [0.100, 1.185, 0.4]}, pose: [-3.150, 0.726]}
  - {shape: {box: [0.100, 1.210, 0.4]}, pose: [-5.250, -0.713]}
  - {shape: {box: [0.100, 0.790, 0.4]}, pose: [-5.250, 0.924]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.577, 0.200]}, start: [5.250, 0.218]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.837, 0.200]}, start: [3.020, -0.609]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.837, 0.200]}, start: [1.180, 0.268]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.837, 0.200]}, start: [-0.920, -0.553]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.837, 0.200]}, start: [-3.280, -0.185]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.837, 0.200]}, start: [-5.120, 0.210]}   # bar
