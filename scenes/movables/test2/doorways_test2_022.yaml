# doorways_test2_022: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000022: agent_radius=0.160 doors=3 doorway=0.443 room=1.640x2.083
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_022
bounds: [-3.430, -1.042, 3.430, 1.042]
robot: robots/disc_agent_r160.urdf
agent_start: [-2.854, -0.748]
object: {name: target, shape: {cylinder: [0.110, 0.200]}, start: [-2.998, 0.416]}
goal: {center: [2.330, 0.092], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.258, 0.4]}, pose: [-1.740, -0.412]}
  - {shape: {box: [0.100, 0.382, 0.4]}, pose: [-1.740, 0.851]}
  - {shape: {box: [0.100, 1.176, 0.4]}, pose: [-0.000, -0.453]}
  - {shape: {box: [0.100, 0.464, 0.4]}, pose: [-0.000, 0.810]}
  - {shape: {box: [0.100, 1.097, 0.4]}, pose: [1.740, -0.493]}
  - {shape: {box: [0.100, 0.544, 0.4]}, pose: [1.740, 0.770]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.643, 0.200]}, start: [-1.610, 0.438]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.383, 0.200]}, start: [0.000, 0.356]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.383, 0.200]}, start: [1.740, 0.276]}   # bar
