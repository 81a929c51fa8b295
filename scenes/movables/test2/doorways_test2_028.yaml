# doorways_test2_028: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000028: agent_radius=0.130 doors=3 doorway=0.412 room=1.520x1.932
# INFEASIBLE by construction: plug2 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test2_028
bounds: [-3.310, -0.966, 3.310, 0.966]
robot: robots/disc_agent_r130.urdf
agent_start: [-2.820, 0.329]
object: {name: target, shape: {cylinder: [0.100, 0.200]}, start: [-2.754, -0.615]}
goal: {center: [2.382, -0.290], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.856, 0.4]}, pose: [-1.740, 0.538]}
  - {shape: {box: [0.100, 0.664, 0.4]}, pose: [-1.740, -0.634]}
  - {shape: {box: [0.340, 0.481, 0.4]}, pose: [0.000, 0.726]}
  - {shape: {box: [0.340, 0.939, 0.4]}, pose: [0.000, -0.496]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-0.135, 0.460]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.135, 0.460]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-0.135, -0.002]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.135, -0.002]}
  - {shape: {box: [0.100, 1.031, 0.4]}, pose: [1.740, 0.450]}
  - {shape: {box: [0.100, 0.489, 0.4]}, pose: [1.740, -0.722]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.352, 0.200]}, start: [-1.740, -0.096]}   # bar
  - {name: plug2, shape: {box: [0.196, 0.508, 0.200]}, start: [0.000, 0.229]}   # box
  - {name: plug3, shape: {box: [0.100, 0.612, 0.200]}, start: [1.610, -0.271]}   # bar
