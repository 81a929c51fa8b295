# doorways_test_020: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000020: agent_radius=0.100 doors=2 doorway=0.355 room=1.400x1.800
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test_020
bounds: [-2.200, -0.900, 2.200, 0.900]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.814, 0.602]
object: {name: target, shape: {cylinder: [0.079, 0.200]}, start: [-1.757, -0.270]}
goal: {center: [1.489, 0.401], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.525, 0.4]}, pose: [-0.750, 0.637]}
  - {shape: {box: [0.100, 0.920, 0.4]}, pose: [-0.750, -0.440]}
  - {shape: {box: [0.100, 0.833, 0.4]}, pose: [0.750, 0.483]}
  - {shape: {box: [0.100, 0.612, 0.4]}, pose: [0.750, -0.594]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.295, 0.200]}, start: [-0.750, 0.197]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.295, 0.200]}, start: [0.750, -0.111]}   # bar
