# corridor_test_038: movables test problem of `regrasp scenes --family corridor --set test`.
# corridor seed 1000038: agent_radius=0.110 boxes=6 corridor=0.297x2.862
# INFEASIBLE by construction: box3 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_test_038
bounds: [-2.970, -1.780, 2.970, 1.780]
robot: robots/disc_agent_r110.urdf
agent_start: [-2.346, -0.621]
object: {name: target, shape: {box: [0.124, 0.124, 0.200]}, start: [-2.297, 0.204]}
goal: {center: [2.343, -0.253], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [1.195, 1.631, 0.4]}, pose: [-0.695, 0.964]}
  - {shape: {box: [1.195, 1.631, 0.4]}, pose: [-0.695, -0.964]}
  - {shape: {box: [0.200, 1.581, 0.4]}, pose: [0.002, 0.989]}
  - {shape: {box: [0.200, 1.581, 0.4]}, pose: [0.002, -0.989]}
  - {shape: {box: [1.467, 1.631, 0.4]}, pose: [0.836, 0.964]}
  - {shape: {box: [1.467, 1.631, 0.4]}, pose: [0.836, -0.964]}
movables:
  - {name: box1, shape: {box: [0.237, 0.237, 0.200]}, start: [-0.908, -0.000]}   # box
  - {name: box2, shape: {box: [0.237, 0.237, 0.200]}, start: [-0.429, -0.000]}   # box
  - {name: box3, shape: {box: [0.196, 0.393, 0.200]}, start: [0.002, -0.000]}   # box
  - {name: box4, shape: {box: [0.237, 0.237, 0.200]}, start: [0.411, -0.000]}   # box
  - {name: box5, shape: {box: [0.237, 0.237, 0.200]}, start: [0.769, -0.000]}   # box
  - {name: box6, shape: {box: [0.237, 0.237, 0.200]}, start: [1.218, -0.000]}   # box
