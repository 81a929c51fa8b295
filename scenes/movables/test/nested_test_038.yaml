# nested_test_038: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000038: agent_radius=0.170 guards=2 doorway=0.482 guard=0.391
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.72, -0.34); guard1 to (-0.07, 0.59)
name: nested_test_038
bounds: [-1.530, -1.181, 1.530, 1.181]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.206, -0.303]
object: {name: target, shape: {box: [0.225, 0.225, 0.200]}, start: [-1.236, 0.196]}
goal: {center: [0.860, 0.209], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.005, 0.4]}, pose: [0.200, -0.679]}
  - {shape: {box: [0.100, 0.875, 0.4]}, pose: [0.200, 0.744]}
movables:
  - {name: plug, shape: {box: [0.100, 0.422, 0.200]}, start: [0.200, 0.065]}   # bar
  - {name: guard1, shape: {box: [0.391, 0.391, 0.200]}, start: [-0.075, 0.552]}   # box
  - {name: guard2, shape: {box: [0.391, 0.391, 0.200]}, start: [-0.075, -0.422]}   # box
