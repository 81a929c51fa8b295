# doorways_dev_009: movables dev problem of `regrasp scenes --family doorways --set dev`.
# doorways seed 9: agent_radius=0.180 doors=6 doorway=0.494 room=1.720x2.214
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_dev_009
bounds: [-6.320, -1.107, 6.320, 1.107]
robot: robots/disc_agent_r180.urdf
agent_start: [5.822, 0.718]
object: {name: target, shape: {box: [0.253, 0.253, 0.200]}, start: [5.814, -0.079]}
goal: {center: [-5.359, 0.396], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.721, 0.4]}, pose: [4.550, -0.746]}
  - {shape: {box: [0.100, 0.999, 0.4]}, pose: [4.550, 0.607]}
  - {shape: {box: [0.100, 0.950, 0.4]}, pose: [2.730, -0.632]}
  - {shape: {box: [0.100, 0.770, 0.4]}, pose: [2.730, 0.722]}
  - {shape: {box: [0.100, 0.922, 0.4]}, pose: [0.910, -0.646]}
  - {shape: {box: [0.100, 0.798, 0.4]}, pose: [0.910, 0.708]}
  - {shape: {box: [0.100, 1.161, 0.4]}, pose: [-0.910, -0.527]}
  - {shape: {box: [0.100, 0.559, 0.4]}, pose: [-0.910, 0.827]}
  - {shape: {box: [0.100, 0.923, 0.4]}, pose: [-2.730, -0.646]}
  - {shape: {box: [0.100, 0.797, 0.4]}, pose: [-2.730, 0.708]}
  - {shape: {box: [0.100, 1.145, 0.4]}, pose: [-4.550, -0.535]}
  - {shape: {box: [0.100, 0.575, 0.4]}, pose: [-4.550, 0.819]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.434, 0.200]}, start: [4.550, -0.139]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.694, 0.200]}, start: [2.860, 0.090]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.434, 0.200]}, start: [0.910, 0.062]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.694, 0.200]}, start: [-0.780, 0.301]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.694, 0.200]}, start: [-2.860, 0.063]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.694, 0.200]}, start: [-4.680, 0.285]}   # bar
