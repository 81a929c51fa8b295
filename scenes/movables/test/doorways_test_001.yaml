# doorways_test_001: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000001: agent_radius=0.110 doors=4 doorway=0.378 room=1.440x1.818
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_001
bounds: [-3.800, -0.909, 3.800, 0.909]
robot: robots/disc_agent_r110.urdf
agent_start: [-3.322, 0.085]
object: {name: target, shape: {box: [0.252, 0.252, 0.200]}, start: [-3.296, -0.642]}
goal: {center: [3.321, 0.198], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.779, 0.4]}, pose: [-2.310, -0.520]}
  - {shape: {box: [0.100, 0.661, 0.4]}, pose: [-2.310, 0.579]}
  - {shape: {box: [0.100, 0.862, 0.4]}, pose: [-0.770, -0.478]}
  - {shape: {box: [0.100, 0.578, 0.4]}, pose: [-0.770, 0.620]}
  - {shape: {box: [0.100, 0.567, 0.4]}, pose: [0.770, -0.626]}
  - {shape: {box: [0.100, 0.873, 0.4]}, pose: [0.770, 0.472]}
  - {shape: {box: [0.100, 0.512, 0.4]}, pose: [2.310, -0.653]}
  - {shape: {box: [0.100, 0.928, 0.4]}, pose: [2.310, 0.445]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.578, 0.200]}, start: [-2.440, 0.059]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.318, 0.200]}, start: [-0.770, 0.142]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.318, 0.200]}, start: [0.770, -0.153]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.318, 0.200]}, start: [2.310, -0.208]}   # bar
