# doorways_test2_005: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000005: agent_radius=0.250 doors=1 doorway=0.655 room=2.000x2.655
# INFEASIBLE by construction: plug1 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test2_005
bounds: [-2.170, -1.328, 2.170, 1.328]
robot: robots/disc_agent_r250.urdf
agent_start: [1.503, 0.270]
object: {name: target, shape: {box: [0.309, 0.309, 0.200]}, start: [1.533, -0.598]}
goal: {center: [-0.782, 0.519], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.340, 0.854, 0.4]}, pose: [0.000, -0.901]}
  - {shape: {box: [0.340, 1.046, 0.4]}, pose: [0.000, 0.804]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.135, -0.449]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-0.135, -0.449]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.135, 0.256]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-0.135, 0.256]}
movables:
  - {name: plug1, shape: {box: [0.196, 0.751, 0.200]}, start: [0.000, -0.096]}   # box
