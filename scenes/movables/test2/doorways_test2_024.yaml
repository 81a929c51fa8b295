# doorways_test2_024: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000024: agent_radius=0.190 doors=6 doorway=0.516 room=1.760x2.276
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_024
bounds: [-6.460, -1.138, 6.460, 1.138]
robot: robots/disc_agent_r190.urdf
agent_start: [-5.930, 0.815]
object: {name: target, shape: {cylinder: [0.150, 0.200]}, start: [-5.986, -0.365]}
goal: {center: [5.725, 0.068], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.155, 0.4]}, pose: [-4.650, 0.560]}
  - {shape: {box: [0.100, 0.605, 0.4]}, pose: [-4.650, -0.836]}
  - {shape: {box: [0.100, 1.273, 0.4]}, pose: [-2.790, 0.502]}
  - {shape: {box: [0.100, 0.487, 0.4]}, pose: [-2.790, -0.894]}
  - {shape: {box: [0.100, 0.357, 0.4]}, pose: [-0.930, 0.959]}
  - {shape: {box: [0.100, 1.403, 0.4]}, pose: [-0.930, -0.437]}
  - {shape: {box: [0.100, 1.134, 0.4]}, pose: [0.930, 0.571]}
  - {shape: {box: [0.100, 0.626, 0.4]}, pose: [0.930, -0.825]}
  - {shape: {box: [0.100, 0.901, 0.4]}, pose: [2.790, 0.688]}
  - {shape: {box: [0.100, 0.859, 0.4]}, pose: [2.790, -0.708]}
  - {shape: {box: [0.100, 1.123, 0.4]}, pose: [4.650, 0.576]}
  - {shape: {box: [0.100, 0.637, 0.4]}, pose: [4.650, -0.820]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.716, 0.200]}, start: [-4.520, -0.275]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.456, 0.200]}, start: [-2.790, -0.393]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.716, 0.200]}, start: [-0.800, 0.523]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.456, 0.200]}, start: [0.930, -0.254]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.456, 0.200]}, start: [2.790, -0.021]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.716, 0.200]}, start: [4.520, -0.243]}   # bar
