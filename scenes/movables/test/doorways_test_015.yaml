# doorways_test_015: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000015: agent_radius=0.180 doors=2 doorway=0.515 room=1.720x2.235
# INFEASIBLE by construction: plug1 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test_015
bounds: [-2.800, -1.118, 2.800, 1.118]
robot: robots/disc_agent_r180.urdf
agent_start: [2.205, 0.264]
object: {name: target, shape: {box: [0.249, 0.249, 0.200]}, start: [2.237, -0.432]}
goal: {center: [-1.615, 0.357], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.340, 0.745, 0.4]}, pose: [0.910, -0.745]}
  - {shape: {box: [0.340, 0.874, 0.4]}, pose: [0.910, 0.680]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.045, -0.347]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.775, -0.347]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.045, 0.218]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.775, 0.218]}
  - {shape: {box: [0.100, 1.075, 0.4]}, pose: [-1.030, -0.580]}
  - {shape: {box: [0.100, 0.644, 0.4]}, pose: [-1.030, 0.795]}
movables:
  - {name: plug1, shape: {box: [0.196, 0.611, 0.200]}, start: [0.910, -0.065]}   # box
  - {name: plug2, shape: {box: [0.100, 0.715, 0.200]}, start: [-0.900, 0.216]}   # bar
