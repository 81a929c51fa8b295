# doorways_test_006: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000006: agent_radius=0.160 doors=5 doorway=0.446 room=1.640x2.086
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_006
bounds: [-5.170, -1.043, 5.170, 1.043]
robot: robots/disc_agent_r160.urdf
agent_start: [4.730, 0.322]
object: {name: target, shape: {cylinder: [0.122, 0.200]}, start: [4.612, -0.713]}
goal: {center: [-4.316, -0.011], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.843, 0.4]}, pose: [3.480, -0.621]}
  - {shape: {box: [0.100, 0.797, 0.4]}, pose: [3.480, 0.645]}
  - {shape: {box: [0.100, 0.461, 0.4]}, pose: [1.740, -0.812]}
  - {shape: {box: [0.100, 1.179, 0.4]}, pose: [1.740, 0.454]}
  - {shape: {box: [0.100, 0.394, 0.4]}, pose: [0.000, -0.846]}
  - {shape: {box: [0.100, 1.246, 0.4]}, pose: [0.000, 0.420]}
  - {shape: {box: [0.100, 0.834, 0.4]}, pose: [-1.740, -0.626]}
  - {shape: {box: [0.100, 0.806, 0.4]}, pose: [-1.740, 0.640]}
  - {shape: {box: [0.100, 0.374, 0.4]}, pose: [-3.480, -0.856]}
  - {shape: {box: [0.100, 1.266, 0.4]}, pose: [-3.480, 0.410]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.646, 0.200]}, start: [3.350, 0.023]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.646, 0.200]}, start: [1.870, -0.359]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.386, 0.200]}, start: [0.000, -0.426]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.646, 0.200]}, start: [-1.870, 0.014]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.646, 0.200]}, start: [-3.350, -0.446]}   # bar
