# doorways_test2_006: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000006: agent_radius=0.110 doors=3 doorway=0.371 room=1.440x1.811
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_006
bounds: [-3.030, -0.906, 3.030, 0.906]
robot: robots/disc_agent_r110.urdf
agent_start: [-2.551, -0.440]
object: {name: target, shape: {box: [0.244, 0.244, 0.200]}, start: [-2.545, 0.591]}
goal: {center: [2.464, -0.049], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.903, 0.4]}, pose: [-1.540, 0.454]}
  - {shape: {box: [0.100, 0.537, 0.4]}, pose: [-1.540, -0.637]}
  - {shape: {box: [0.100, 1.036, 0.4]}, pose: [0.000, 0.388]}
  - {shape: {box: [0.100, 0.404, 0.4]}, pose: [0.000, -0.703]}
  - {shape: {box: [0.100, 0.911, 0.4]}, pose: [1.540, 0.450]}
  - {shape: {box: [0.100, 0.529, 0.4]}, pose: [1.540, -0.641]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.311, 0.200]}, start: [-1.540, -0.183]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.571, 0.200]}, start: [0.130, -0.316]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.311, 0.200]}, start: [1.540, -0.191]}   # bar
