# doorways_test2_014: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000014: agent_radius=0.110 doors=4 doorway=0.339 room=1.440x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_014
bounds: [-3.800, -0.900, 3.800, 0.900]
robot: robots/disc_agent_r110.urdf
agent_start: [-3.330, 0.625]
object: {name: target, shape: {box: [0.187, 0.187, 0.200]}, start: [-3.298, -0.199]}
goal: {center: [3.118, -0.013], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.004, 0.4]}, pose: [-2.310, 0.398]}
  - {shape: {box: [0.100, 0.458, 0.4]}, pose: [-2.310, -0.671]}
  - {shape: {box: [0.100, 0.674, 0.4]}, pose: [-0.770, 0.563]}
  - {shape: {box: [0.100, 0.786, 0.4]}, pose: [-0.770, -0.507]}
  - {shape: {box: [0.100, 0.764, 0.4]}, pose: [0.770, 0.518]}
  - {shape: {box: [0.100, 0.698, 0.4]}, pose: [0.770, -0.551]}
  - {shape: {box: [0.100, 0.516, 0.4]}, pose: [2.310, 0.642]}
  - {shape: {box: [0.100, 0.946, 0.4]}, pose: [2.310, -0.427]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.279, 0.200]}, start: [-2.310, -0.273]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.539, 0.200]}, start: [-0.900, 0.056]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.279, 0.200]}, start: [0.770, -0.033]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.539, 0.200]}, start: [2.180, 0.215]}   # bar
