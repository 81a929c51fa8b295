# doorways_test_035: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000035: agent_radius=0.120 doors=3 doorway=0.387 room=1.480x1.867
# INFEASIBLE by construction: plug1 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test_035
bounds: [-3.230, -0.934, 3.230, 0.934]
robot: robots/disc_agent_r120.urdf
agent_start: [2.777, 0.224]
object: {name: target, shape: {cylinder: [0.099, 0.200]}, start: [2.737, -0.650]}
goal: {center: [-2.455, -0.101], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.340, 0.700, 0.4]}, pose: [1.580, 0.583]}
  - {shape: {box: [0.340, 0.679, 0.4]}, pose: [1.580, -0.594]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.715, 0.208]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.445, 0.208]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.715, -0.229]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.445, -0.229]}
  - {shape: {box: [0.100, 0.372, 0.4]}, pose: [-0.120, 0.747]}
  - {shape: {box: [0.100, 1.107, 0.4]}, pose: [-0.120, -0.380]}
  - {shape: {box: [0.100, 0.903, 0.4]}, pose: [-1.700, 0.482]}
  - {shape: {box: [0.100, 0.577, 0.4]}, pose: [-1.700, -0.645]}
movables:
  - {name: plug1, shape: {box: [0.196, 0.483, 0.200]}, start: [1.580, -0.010]}   # box
  - {name: plug2, shape: {box: [0.100, 0.587, 0.200]}, start: [-0.250, 0.368]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.327, 0.200]}, start: [-1.700, -0.163]}   # bar
