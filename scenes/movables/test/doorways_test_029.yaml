# doorways_test_029: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000029: agent_radius=0.210 doors=4 doorway=0.562 room=1.840x2.402
# INFEASIBLE by construction: plug2 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test_029
bounds: [-4.920, -1.201, 4.920, 1.201]
robot: robots/disc_agent_r210.urdf
agent_start: [-4.349, -0.771]
object: {name: target, shape: {box: [0.329, 0.329, 0.200]}, start: [-4.296, 0.472]}
goal: {center: [4.126, -0.635], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.443, 0.4]}, pose: [-3.030, 0.980]}
  - {shape: {box: [0.100, 1.397, 0.4]}, pose: [-3.030, -0.502]}
  - {shape: {box: [0.340, 1.225, 0.4]}, pose: [-0.970, 0.589]}
  - {shape: {box: [0.340, 0.515, 0.4]}, pose: [-0.970, -0.944]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.105, -0.049]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-0.835, -0.049]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.105, -0.661]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-0.835, -0.661]}
  - {shape: {box: [0.100, 1.110, 0.4]}, pose: [1.090, 0.646]}
  - {shape: {box: [0.100, 0.730, 0.4]}, pose: [1.090, -0.836]}
  - {shape: {box: [0.100, 0.488, 0.4]}, pose: [3.030, 0.957]}
  - {shape: {box: [0.100, 1.352, 0.4]}, pose: [3.030, -0.525]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.762, 0.200]}, start: [-2.900, 0.477]}   # bar
  - {name: plug2, shape: {box: [0.196, 0.658, 0.200]}, start: [-0.970, -0.355]}   # box
  - {name: plug3, shape: {box: [0.100, 0.762, 0.200]}, start: [0.960, -0.190]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.762, 0.200]}, start: [3.160, 0.432]}   # bar
