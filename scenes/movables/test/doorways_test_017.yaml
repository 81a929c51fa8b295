# doorways_test_017: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000017: agent_radius=0.170 doors=3 doorway=0.464 room=1.680x2.144
# INFEASIBLE by construction: plug1 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test_017
bounds: [-3.630, -1.072, 3.630, 1.072]
robot: robots/disc_agent_r170.urdf
agent_start: [-3.050, -0.701]
object: {name: target, shape: {box: [0.268, 0.268, 0.200]}, start: [-3.147, -0.247]}
goal: {center: [2.654, 0.364], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.340, 0.964, 0.4]}, pose: [-1.780, -0.590]}
  - {shape: {box: [0.340, 0.616, 0.4]}, pose: [-1.780, 0.764]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.915, -0.083]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.645, -0.083]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.915, 0.431]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-1.645, 0.431]}
  - {shape: {box: [0.100, 1.288, 0.4]}, pose: [0.120, -0.428]}
  - {shape: {box: [0.100, 0.392, 0.4]}, pose: [0.120, 0.876]}
  - {shape: {box: [0.100, 1.238, 0.4]}, pose: [1.900, -0.453]}
  - {shape: {box: [0.100, 0.442, 0.4]}, pose: [1.900, 0.851]}
movables:
  - {name: plug1, shape: {box: [0.196, 0.560, 0.200]}, start: [-1.780, 0.174]}   # box
  - {name: plug2, shape: {box: [0.100, 0.404, 0.200]}, start: [0.120, 0.448]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.404, 0.200]}, start: [1.900, 0.398]}   # bar
