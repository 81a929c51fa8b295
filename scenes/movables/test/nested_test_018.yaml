# nested_test_018: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000018: agent_radius=0.180 guards=1 doorway=0.462 guard=0.271
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.76, -0.96); guard1 to (-0.85, 0.98)
name: nested_test_018
bounds: [-1.570, -1.191, 1.570, 1.191]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.227, -0.605]
object: {name: target, shape: {box: [0.212, 0.212, 0.200]}, start: [-1.153, -0.030]}
goal: {center: [0.975, 0.197], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.763, 0.4]}, pose: [0.200, 0.810]}
  - {shape: {box: [0.100, 1.157, 0.4]}, pose: [0.200, -0.613]}
movables:
  - {name: plug, shape: {box: [0.100, 0.402, 0.200]}, start: [0.200, 0.197]}   # bar
  - {name: guard1, shape: {box: [0.271, 0.271, 0.200]}, start: [-0.015, -0.220]}   # box
