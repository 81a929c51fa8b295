# doorways_test2_035: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000035: agent_radius=0.240 doors=3 doorway=0.615 room=1.960x2.575
# INFEASIBLE by construction: plug3 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test2_035
bounds: [-4.190, -1.288, 4.190, 1.288]
robot: robots/disc_agent_r240.urdf
agent_start: [-3.631, -0.291]
object: {name: target, shape: {box: [0.371, 0.371, 0.200]}, start: [-3.661, 0.598]}
goal: {center: [2.686, 0.081], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.466, 0.4]}, pose: [-2.180, 0.555]}
  - {shape: {box: [0.100, 0.495, 0.4]}, pose: [-2.180, -1.040]}
  - {shape: {box: [0.100, 0.963, 0.4]}, pose: [-0.120, 0.806]}
  - {shape: {box: [0.100, 0.998, 0.4]}, pose: [-0.120, -0.789]}
  - {shape: {box: [0.340, 0.689, 0.4]}, pose: [2.060, 0.943]}
  - {shape: {box: [0.340, 1.172, 0.4]}, pose: [2.060, -0.702]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.925, 0.574]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [2.195, 0.574]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.925, -0.091]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [2.195, -0.091]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.815, 0.200]}, start: [-2.050, -0.485]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.815, 0.200]}, start: [-0.250, 0.018]}   # bar
  - {name: plug3, shape: {box: [0.196, 0.711, 0.200]}, start: [2.060, 0.242]}   # box
