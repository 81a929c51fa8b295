# nested_test_011: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000011: agent_radius=0.190 guards=2 doorway=0.521 guard=0.335
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.32, -0.41); guard2 to (-0.09, 0.87)
name: nested_test_011
bounds: [-1.610, -1.241, 1.610, 1.241]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.277, -0.189]
object: {name: target, shape: {cylinder: [0.150, 0.200]}, start: [-1.179, 0.450]}
goal: {center: [0.724, -0.092], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.988, 0.4]}, pose: [0.200, 0.747]}
  - {shape: {box: [0.100, 0.972, 0.4]}, pose: [0.200, -0.754]}
movables:
  - {name: plug, shape: {box: [0.100, 0.461, 0.200]}, start: [0.200, -0.008]}   # bar
  - {name: guard1, shape: {box: [0.335, 0.335, 0.200]}, start: [-0.047, -0.486]}   # box
  - {name: guard2, shape: {box: [0.335, 0.335, 0.200]}, start: [-0.047, 0.470]}   # box
