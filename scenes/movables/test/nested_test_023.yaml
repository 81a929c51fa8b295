# nested_test_023: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000023: agent_radius=0.170 guards=1 doorway=0.489 guard=0.319
# feasible by reference: reference: 1 blocker(s) parked; plug to (-1.48, 0.94)
name: nested_test_023
bounds: [-1.530, -1.185, 1.530, 1.185]
robot: robots/disc_agent_r170.urdf
agent_start: [1.211, 0.420]
object: {name: target, shape: {box: [0.289, 0.289, 0.200]}, start: [1.184, -0.358]}
goal: {center: [-0.702, -0.385], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.881, 0.4]}, pose: [-0.200, -0.744]}
  - {shape: {box: [0.100, 1.000, 0.4]}, pose: [-0.200, 0.685]}
movables:
  - {name: plug, shape: {box: [0.100, 0.429, 0.200]}, start: [-0.200, -0.060]}   # bar
  - {name: guard1, shape: {box: [0.319, 0.319, 0.200]}, start: [0.039, 0.394]}   # box
