# doorways_test2_032: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000032: agent_radius=0.230 doors=5 doorway=0.572 room=1.920x2.492
# INFEASIBLE by construction: plug2 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test2_032
bounds: [-6.130, -1.246, 6.130, 1.246]
robot: robots/disc_agent_r230.urdf
agent_start: [5.571, 0.452]
object: {name: target, shape: {box: [0.375, 0.375, 0.200]}, start: [5.624, -0.758]}
goal: {center: [-5.656, 0.728], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.518, 0.4]}, pose: [4.160, -0.987]}
  - {shape: {box: [0.100, 1.402, 0.4]}, pose: [4.160, 0.545]}
  - {shape: {box: [0.340, 0.696, 0.4]}, pose: [2.020, -0.898]}
  - {shape: {box: [0.340, 1.124, 0.4]}, pose: [2.020, 0.684]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [2.155, -0.525]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.885, -0.525]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [2.155, 0.097]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.885, 0.097]}
  - {shape: {box: [0.100, 1.061, 0.4]}, pose: [-0.120, -0.716]}
  - {shape: {box: [0.100, 0.859, 0.4]}, pose: [-0.120, 0.817]}
  - {shape: {box: [0.100, 0.542, 0.4]}, pose: [-2.140, -0.975]}
  - {shape: {box: [0.100, 1.378, 0.4]}, pose: [-2.140, 0.557]}
  - {shape: {box: [0.100, 1.132, 0.4]}, pose: [-4.160, -0.680]}
  - {shape: {box: [0.100, 0.788, 0.4]}, pose: [-4.160, 0.852]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.512, 0.200]}, start: [4.160, -0.442]}   # bar
  - {name: plug2, shape: {box: [0.196, 0.668, 0.200]}, start: [2.020, -0.214]}   # box
  - {name: plug3, shape: {box: [0.100, 0.772, 0.200]}, start: [-0.250, 0.101]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.772, 0.200]}, start: [-2.010, -0.418]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.772, 0.200]}, start: [-4.030, 0.172]}   # bar
