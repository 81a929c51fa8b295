# doorways_test2_034: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000034: agent_radius=0.130 doors=6 doorway=0.382 room=1.520x1.902
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_034
bounds: [-5.620, -0.951, 5.620, 0.951]
robot: robots/disc_agent_r130.urdf
agent_start: [5.079, -0.331]
object: {name: target, shape: {cylinder: [0.114, 0.200]}, start: [5.200, 0.321]}
goal: {center: [-4.793, 0.044], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.675, 0.4]}, pose: [4.050, -0.613]}
  - {shape: {box: [0.100, 0.845, 0.4]}, pose: [4.050, 0.528]}
  - {shape: {box: [0.100, 0.727, 0.4]}, pose: [2.430, -0.587]}
  - {shape: {box: [0.100, 0.793, 0.4]}, pose: [2.430, 0.555]}
  - {shape: {box: [0.100, 0.426, 0.4]}, pose: [0.810, -0.738]}
  - {shape: {box: [0.100, 1.094, 0.4]}, pose: [0.810, 0.404]}
  - {shape: {box: [0.100, 0.478, 0.4]}, pose: [-0.810, -0.712]}
  - {shape: {box: [0.100, 1.042, 0.4]}, pose: [-0.810, 0.430]}
  - {shape: {box: [0.100, 0.832, 0.4]}, pose: [-2.430, -0.535]}
  - {shape: {box: [0.100, 0.688, 0.4]}, pose: [-2.430, 0.607]}
  - {shape: {box: [0.100, 0.386, 0.4]}, pose: [-4.050, -0.758]}
  - {shape: {box: [0.100, 1.134, 0.4]}, pose: [-4.050, 0.384]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.322, 0.200]}, start: [4.050, -0.085]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.322, 0.200]}, start: [2.430, -0.033]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.582, 0.200]}, start: [0.680, -0.334]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.322, 0.200]}, start: [-0.810, -0.282]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.582, 0.200]}, start: [-2.300, 0.072]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.582, 0.200]}, start: [-4.180, -0.374]}   # bar
