# doorways_dev_004: movables dev problem of `regrasp scenes --family doorways --set dev`.
# doorways seed 4: agent_radius=0.170 doors=4 doorway=0.494 room=1.680x2.174
# INFEASIBLE by construction: plug3 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_dev_004
bounds: [-4.520, -1.087, 4.520, 1.087]
robot: robots/disc_agent_r170.urdf
agent_start: [-3.956, 0.226]
object: {name: target, shape: {cylinder: [0.143, 0.200]}, start: [-4.003, -0.371]}
goal: {center: [4.060, 0.285], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.146, 0.4]}, pose: [-2.790, 0.514]}
  - {shape: {box: [0.100, 0.534, 0.4]}, pose: [-2.790, -0.820]}
  - {shape: {box: [0.100, 0.660, 0.4]}, pose: [-1.010, 0.757]}
  - {shape: {box: [0.100, 1.020, 0.4]}, pose: [-1.010, -0.577]}
  - {shape: {box: [0.340, 0.387, 0.4]}, pose: [0.890, 0.894]}
  - {shape: {box: [0.340, 1.193, 0.4]}, pose: [0.890, -0.491]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.755, 0.675]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.025, 0.675]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [0.755, 0.131]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.025, 0.131]}
  - {shape: {box: [0.100, 1.156, 0.4]}, pose: [2.790, 0.509]}
  - {shape: {box: [0.100, 0.524, 0.4]}, pose: [2.790, -0.825]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.434, 0.200]}, start: [-2.790, -0.306]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.434, 0.200]}, start: [-1.010, 0.180]}   # bar
  - {name: plug3, shape: {box: [0.196, 0.590, 0.200]}, start: [0.890, 0.403]}   # box
  - {name: plug4, shape: {box: [0.100, 0.694, 0.200]}, start: [2.920, -0.316]}   # bar
