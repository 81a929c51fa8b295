# doorways_test_038: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000038: agent_radius=0.240 doors=2 doorway=0.597 room=1.960x2.557
# INFEASIBLE by construction: plug1 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test_038
bounds: [-3.160, -1.279, 3.160, 1.279]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.622, 0.705]
object: {name: target, shape: {box: [0.342, 0.342, 0.200]}, start: [-2.552, -0.107]}
goal: {center: [2.330, -0.817], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.340, 1.277, 0.4]}, pose: [-1.030, 0.640]}
  - {shape: {box: [0.340, 0.583, 0.4]}, pose: [-1.030, -0.987]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.165, -0.024]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-0.895, -0.024]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.165, -0.671]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-0.895, -0.671]}
  - {shape: {box: [0.100, 1.139, 0.4]}, pose: [1.150, 0.709]}
  - {shape: {box: [0.100, 0.821, 0.4]}, pose: [1.150, -0.868]}
movables:
  - {name: plug1, shape: {box: [0.196, 0.693, 0.200]}, start: [-1.030, -0.347]}   # box
  - {name: plug2, shape: {box: [0.100, 0.797, 0.200]}, start: [1.020, -0.159]}   # bar
