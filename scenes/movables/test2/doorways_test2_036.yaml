# doorways_test2_036: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000036: agent_radius=0.160 doors=2 doorway=0.429 room=1.640x2.069
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_036
bounds: [-2.560, -1.035, 2.560, 1.035]
robot: robots/disc_agent_r160.urdf
agent_start: [2.115, -0.086]
object: {name: target, shape: {box: [0.226, 0.226, 0.200]}, start: [2.053, -0.704]}
goal: {center: [-2.100, -0.316], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.468, 0.4]}, pose: [0.870, -0.801]}
  - {shape: {box: [0.100, 1.172, 0.4]}, pose: [0.870, 0.448]}
  - {shape: {box: [0.100, 1.167, 0.4]}, pose: [-0.870, -0.451]}
  - {shape: {box: [0.100, 0.474, 0.4]}, pose: [-0.870, 0.798]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.369, 0.200]}, start: [0.870, -0.352]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.369, 0.200]}, start: [-0.870, 0.347]}   # bar
