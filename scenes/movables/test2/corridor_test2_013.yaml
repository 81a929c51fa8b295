# corridor_test2_013: movables test2 problem of `regrasp scenes --family corridor --set test2`.
# corridor seed 2000013: agent_radius=0.150 boxes=1 corridor=0.437x0.626
# INFEASIBLE by construction: box1 fills a chamber of the corridor and is wider than the corridor on both sides (2 mm play): it cannot leave, and nothing passes it
name: corridor_test2_013
bounds: [-2.002, -1.396, 2.002, 1.396]
robot: robots/disc_agent_r150.urdf
agent_start: [1.407, -0.401]
object: {name: target, shape: {cylinder: [0.096, 0.200]}, start: [1.494, 1.015]}
goal: {center: [-1.422, 0.743], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.274, 1.177, 0.4]}, pose: [-0.113, 0.807]}
  - {shape: {box: [0.274, 1.177, 0.4]}, pose: [-0.113, -0.807]}
  - {shape: {box: [0.200, 1.127, 0.4]}, pose: [-0.350, 0.832]}
  - {shape: {box: [0.200, 1.127, 0.4]}, pose: [-0.350, -0.832]}
  - {shape: {box: [0.152, 1.177, 0.4]}, pose: [-0.526, 0.807]}
  - {shape: {box: [0.152, 1.177, 0.4]}, pose: [-0.526, -0.807]}
movables:
  - {name: box1, shape: {box: [0.196, 0.533, 0.200]}, start: [-0.349, -0.000]}   # box
