# nested_test_027: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000027: agent_radius=0.180 guards=1 doorway=0.493 guard=0.275
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.04, 0.67)
name: nested_test_027
bounds: [-1.570, -1.207, 1.570, 1.207]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.120, -0.801]
object: {name: target, shape: {cylinder: [0.148, 0.200]}, start: [-1.114, 0.246]}
goal: {center: [1.052, 0.742], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.931, 0.4]}, pose: [0.200, 0.741]}
  - {shape: {box: [0.100, 0.989, 0.4]}, pose: [0.200, -0.712]}
movables:
  - {name: plug, shape: {box: [0.100, 0.433, 0.200]}, start: [0.200, 0.029]}   # bar
  - {name: guard1, shape: {box: [0.275, 0.275, 0.200]}, start: [-0.017, -0.405]}   # box
