# doorways_test_030: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000030: agent_radius=0.160 doors=3 doorway=0.421 room=1.640x2.061
# INFEASIBLE by construction: plug1 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test_030
bounds: [-3.550, -1.031, 3.550, 1.031]
robot: robots/disc_agent_r160.urdf
agent_start: [-2.975, 0.309]
object: {name: target, shape: {box: [0.241, 0.241, 0.200]}, start: [-3.029, 0.736]}
goal: {center: [3.020, -0.512], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.340, 1.105, 0.4]}, pose: [-1.740, 0.478]}
  - {shape: {box: [0.340, 0.435, 0.4]}, pose: [-1.740, -0.813]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.875, -0.099]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.605, -0.099]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.875, -0.570]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.605, -0.570]}
  - {shape: {box: [0.100, 1.173, 0.4]}, pose: [0.120, 0.444]}
  - {shape: {box: [0.100, 0.467, 0.4]}, pose: [0.120, -0.797]}
  - {shape: {box: [0.100, 1.279, 0.4]}, pose: [1.860, 0.391]}
  - {shape: {box: [0.100, 0.361, 0.4]}, pose: [1.860, -0.850]}
movables:
  - {name: plug1, shape: {box: [0.196, 0.517, 0.200]}, start: [-1.740, -0.335]}   # box
  - {name: plug2, shape: {box: [0.100, 0.621, 0.200]}, start: [0.250, -0.353]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.361, 0.200]}, start: [1.860, -0.459]}   # bar
