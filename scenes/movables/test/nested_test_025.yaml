# nested_test_025: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000025: agent_radius=0.200 guards=1 doorway=0.546 guard=0.303
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.64, 0.10)
name: nested_test_025
bounds: [-1.650, -1.273, 1.650, 1.273]
robot: robots/disc_agent_r200.urdf
agent_start: [1.284, 0.371]
object: {name: target, shape: {cylinder: [0.125, 0.200]}, start: [1.287, -0.541]}
goal: {center: [-0.922, 0.067], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.102, 0.4]}, pose: [-0.200, -0.722]}
  - {shape: {box: [0.100, 0.898, 0.4]}, pose: [-0.200, 0.824]}
movables:
  - {name: plug, shape: {box: [0.100, 0.486, 0.200]}, start: [-0.200, 0.102]}   # bar
  - {name: guard1, shape: {box: [0.303, 0.303, 0.200]}, start: [0.031, 0.577]}   # box
