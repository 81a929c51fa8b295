# doorways_test_039: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000039: agent_radius=0.100 doors=6 doorway=0.309 room=1.400x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_039
bounds: [-5.200, -0.900, 5.200, 0.900]
robot: robots/disc_agent_r100.urdf
agent_start: [-4.715, -0.012]
object: {name: target, shape: {cylinder: [0.063, 0.200]}, start: [-4.681, -0.325]}
goal: {center: [4.726, -0.005], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.454, 0.4]}, pose: [-3.750, 0.673]}
  - {shape: {box: [0.100, 1.038, 0.4]}, pose: [-3.750, -0.381]}
  - {shape: {box: [0.100, 0.727, 0.4]}, pose: [-2.250, 0.537]}
  - {shape: {box: [0.100, 0.764, 0.4]}, pose: [-2.250, -0.518]}
  - {shape: {box: [0.100, 0.440, 0.4]}, pose: [-0.750, 0.680]}
  - {shape: {box: [0.100, 1.052, 0.4]}, pose: [-0.750, -0.374]}
  - {shape: {box: [0.100, 0.468, 0.4]}, pose: [0.750, 0.666]}
  - {shape: {box: [0.100, 1.024, 0.4]}, pose: [0.750, -0.388]}
  - {shape: {box: [0.100, 0.816, 0.4]}, pose: [2.250, 0.492]}
  - {shape: {box: [0.100, 0.675, 0.4]}, pose: [2.250, -0.562]}
  - {shape: {box: [0.100, 0.884, 0.4]}, pose: [3.750, 0.458]}
  - {shape: {box: [0.100, 0.607, 0.4]}, pose: [3.750, -0.596]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.249, 0.200]}, start: [-3.750, 0.292]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.509, 0.200]}, start: [-2.120, 0.019]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.249, 0.200]}, start: [-0.750, 0.306]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.249, 0.200]}, start: [0.750, 0.278]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.509, 0.200]}, start: [2.380, -0.070]}   # bar
  - {name: plug6, shape: {box: [0.100, 0.509, 0.200]}, start: [3.620, -0.138]}   # bar
