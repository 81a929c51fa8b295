# doorways_dev_005: movables dev problem of `regrasp scenes --family doorways --set dev`.
# doorways seed 5: agent_radius=0.210 doors=2 doorway=0.526 room=1.840x2.366
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_dev_005
bounds: [-2.860, -1.183, 2.860, 1.183]
robot: robots/disc_agent_r210.urdf
agent_start: [2.246, 0.380]
object: {name: target, shape: {cylinder: [0.122, 0.200]}, start: [2.323, -0.514]}
goal: {center: [-1.891, 0.316], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.462, 0.4]}, pose: [0.970, -0.952]}
  - {shape: {box: [0.100, 1.378, 0.4]}, pose: [0.970, 0.494]}
  - {shape: {box: [0.100, 0.449, 0.4]}, pose: [-0.970, -0.959]}
  - {shape: {box: [0.100, 1.391, 0.4]}, pose: [-0.970, 0.488]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.466, 0.200]}, start: [0.970, -0.458]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.726, 0.200]}, start: [-1.100, -0.471]}   # bar
