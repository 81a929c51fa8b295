# doorways_test_007: movables test problem of `regrasp scenes --family doorways --set test`.
# doorways seed 1000007: agent_radius=0.180 doors=5 doorway=0.518 room=1.720x2.238
# INFEASIBLE by construction: plug1 fills a chamber of its channel and is wider than the channel on both sides (2 mm play): it cannot leave, and nothing passes it
name: doorways_test_007
bounds: [-5.530, -1.119, 5.530, 1.119]
robot: robots/disc_agent_r180.urdf
agent_start: [-5.076, 0.405]
object: {name: target, shape: {cylinder: [0.180, 0.200]}, start: [-5.079, -0.626]}
goal: {center: [4.760, -0.474], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.340, 0.323, 0.4]}, pose: [-3.640, -0.958]}
  - {shape: {box: [0.340, 1.297, 0.4]}, pose: [-3.640, 0.471]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-3.775, -0.771]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-3.505, -0.771]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-3.775, -0.203]}
  - {shape: {box: [0.070, 0.050, 0.4]}, pose: [-3.505, -0.203]}
  - {shape: {box: [0.100, 0.757, 0.4]}, pose: [-1.700, -0.740]}
  - {shape: {box: [0.100, 0.963, 0.4]}, pose: [-1.700, 0.638]}
  - {shape: {box: [0.100, 1.035, 0.4]}, pose: [0.120, -0.601]}
  - {shape: {box: [0.100, 0.685, 0.4]}, pose: [0.120, 0.777]}
  - {shape: {box: [0.100, 0.584, 0.4]}, pose: [1.940, -0.827]}
  - {shape: {box: [0.100, 1.136, 0.4]}, pose: [1.940, 0.551]}
  - {shape: {box: [0.100, 0.825, 0.4]}, pose: [3.760, -0.706]}
  - {shape: {box: [0.100, 0.895, 0.4]}, pose: [3.760, 0.672]}
movables:
  - {name: plug1, shape: {box: [0.196, 0.614, 0.200]}, start: [-3.640, -0.487]}   # box
  - {name: plug2, shape: {box: [0.100, 0.718, 0.200]}, start: [-1.570, -0.103]}   # bar
  - {name: plug3, shape: {box: [0.100, 0.718, 0.200]}, start: [0.250, 0.175]}   # bar
  - {name: plug4, shape: {box: [0.100, 0.718, 0.200]}, start: [2.070, -0.276]}   # bar
  - {name: plug5, shape: {box: [0.100, 0.718, 0.200]}, start: [3.630, -0.035]}   # bar
