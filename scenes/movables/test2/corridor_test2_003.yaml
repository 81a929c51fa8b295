# corridor_test2_003: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000003: agent_radius=0.210 boxes=1 corridor=0.532x0.517
# INFEASIBLE by construction: box1 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_test2_003
bounds: [-2.235, -1.658, 2.235, 1.658]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.735, -0.054]
object: {name: target, shape: {cylinder: [0.136, 0.200]}, start: [-1.871, 0.795]}
goal: {center: [1.584, -0.933], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.153, 1.392, 0.4]}, pose: [0.154, -0.962]}
  - {shape: {box: [0.153, 1.392, 0.4]}, pose: [0.154, 0.962]}
  - {shape: {box: [0.200, 1.342, 0.4]}, pose: [0.330, -0.987]}
  - {shape: {box: [0.200, 1.342, 0.4]}, pose: [0.330, 0.987]}
  - {shape: {box: [0.164, 1.392, 0.4]}, pose: [0.512, -0.962]}
  - {shape: {box: [0.164, 1.392, 0.4]}, pose: [0.512, 0.962]}
movables:
  - {name: box1, shape: {box: [0.196, 0.628, 0.200]}, start: [0.330, 0.000]}   # box
