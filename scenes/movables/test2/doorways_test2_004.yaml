# doorways_test2_004: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000004: agent_radius=0.140 doors=4 doorway=0.436 room=1.560x1.996
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_004
bounds: [-4.100, -0.998, 4.100, 0.998]
robot: robots/disc_agent_r140.urdf
agent_start: [-3.581, 0.408]
object: {name: target, shape: {cylinder: [0.140, 0.200]}, start: [-3.570, -0.334]}
goal: {center: [3.525, 0.373], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.925, 0.4]}, pose: [-2.490, 0.536]}
  - {shape: {box: [0.100, 0.635, 0.4]}, pose: [-2.490, -0.681]}
  - {shape: {box: [0.100, 0.938, 0.4]}, pose: [-0.830, 0.529]}
  - {shape: {box: [0.100, 0.622, 0.4]}, pose: [-0.830, -0.687]}
  - {shape: {box: [0.100, 0.427, 0.4]}, pose: [0.830, 0.785]}
  - {shape: {box: [0.100, 1.133, 0.4]}, pose: [0.830, -0.432]}
  - {shape: {box: [0.100, 0.747, 0.4]}, pose: [2.490, 0.625]}
  - {shape: {box: [0.100, 0.813, 0.4]}, pose: [2.490, -0.592]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.636, 0.200]}, start: [-2.620, -0.145]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.636, 0.200]}, start: [-0.700, -0.158]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.376, 0.200]}, start: [0.830, 0.353]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.636, 0.200]}, start: [2.360, 0.033]}   # bar
