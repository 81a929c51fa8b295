# doorways_test2_013: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000013: agent_radius=0.140 doors=3 doorway=0.437 room=1.560x1.997
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_013
bounds: [-3.270, -0.999, 3.270, 0.999]
robot: robots/disc_agent_r140.urdf
agent_start: [2.780, 0.370]
object: {name: target, shape: {cylinder: [0.121, 0.200]}, start: [2.719, -0.503]}
goal: {center: [-2.383, -0.183], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.205, 0.4]}, pose: [1.660, 0.396]}
  - {shape: {box: [0.100, 0.356, 0.4]}, pose: [1.660, -0.821]}
  - {shape: {box: [0.100, 0.375, 0.4]}, pose: [-0.000, 0.811]}
  - {shape: {box: [0.100, 1.185, 0.4]}, pose: [-0.000, -0.406]}
  - {shape: {box: [0.100, 0.884, 0.4]}, pose: [-1.660, 0.557]}
  - {shape: {box: [0.100, 0.677, 0.4]}, pose: [-1.660, -0.660]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.377, 0.200]}, start: [1.660, -0.425]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.377, 0.200]}, start: [0.000, 0.404]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.377, 0.200]}, start: [-1.660, -0.104]}   # bar
