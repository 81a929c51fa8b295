# doorways_test2_026: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000026: agent_radius=0.100 doors=3 doorway=0.308 room=1.400x1.800
# INFEASIBLE by construction: plug1 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test2_026
bounds: [-3.070, -0.900, 3.070, 0.900]
robot: robots/disc_agent_r100.urdf
agent_start: [2.547, 0.440]
object: {name: target, shape: {box: [0.178, 0.178, 0.200]}, start: [2.564, -0.379]}
goal: {center: [-2.591, -0.146], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.340, 0.662, 0.4]}, pose: [1.500, 0.569]}
  - {shape: {box: [0.340, 0.730, 0.4]}, pose: [1.500, -0.535]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.635, 0.213]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.365, 0.213]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.635, -0.145]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [1.365, -0.145]}
  - {shape: {box: [0.100, 1.058, 0.4]}, pose: [-0.120, 0.371]}
  - {shape: {box: [0.100, 0.434, 0.4]}, pose: [-0.120, -0.683]}
  - {shape: {box: [0.100, 0.749, 0.4]}, pose: [-1.620, 0.526]}
  - {shape: {box: [0.100, 0.743, 0.4]}, pose: [-1.620, -0.529]}
movables:
  - {name: plug1, shape: {box: [0.196, 0.404, 0.200]}, start: [1.500, 0.034]}   # box
  - {name: plug2, shape: {box: [0.100, 0.248, 0.200]}, start: [-0.120, -0.312]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.508, 0.200]}, start: [-1.490, -0.003]}   # bar
