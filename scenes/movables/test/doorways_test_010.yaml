# doorways_test_010: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000010: agent_radius=0.230 doors=5 doorway=0.586 room=1.920x2.506
# INFEASIBLE by construction: plug4 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test_010
bounds: [-6.130, -1.253, 6.130, 1.253]
robot: robots/disc_agent_r230.urdf
agent_start: [5.609, -0.780]
object: {name: target, shape: {box: [0.388, 0.388, 0.200]}, start: [5.506, -0.030]}
goal: {center: [-5.621, 0.761], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.386, 0.4]}, pose: [4.160, 1.060]}
  - {shape: {box: [0.100, 1.534, 0.4]}, pose: [4.160, -0.486]}
  - {shape: {box: [0.100, 1.057, 0.4]}, pose: [2.140, 0.724]}
  - {shape: {box: [0.100, 0.863, 0.4]}, pose: [2.140, -0.822]}
  - {shape: {box: [0.100, 1.075, 0.4]}, pose: [0.120, 0.715]}
  - {shape: {box: [0.100, 0.845, 0.4]}, pose: [0.120, -0.831]}
  - {shape: {box: [0.340, 0.791, 0.4]}, pose: [-2.020, 0.858]}
  - {shape: {box: [0.340, 1.029, 0.4]}, pose: [-2.020, -0.738]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.885, 0.437]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-2.155, 0.437]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.885, -0.199]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-2.155, -0.199]}
  - {shape: {box: [0.100, 0.839, 0.4]}, pose: [-4.160, 0.834]}
  - {shape: {box: [0.100, 1.081, 0.4]}, pose: [-4.160, -0.712]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.526, 0.200]}, start: [4.160, 0.574]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.526, 0.200]}, start: [2.140, -0.097]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.786, 0.200]}, start: [0.250, -0.115]}   # bar
  - {name: plug4, shape: {box: [0.196, 0.682, 0.200]}, start: [-2.020, 0.119]}   # box
  - {name: plug5, shape: {box: [0.100, 0.786, 0.200]}, start: [-4.030, 0.121]}   # bar
