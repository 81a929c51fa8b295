# nested_dev_006: movables dev problem of `regrasp scenes --family nested --set dev`.
# nested seed 6: agent_radius=0.140 guards=2 doorway=0.387 guard=0.395
# feasible by reference: reference: 2 blocker(s) parked; guard1 to (-0.66, 0.28); plug to (1.30, -0.88)
name: nested_dev_006
bounds: [-1.430, -1.074, 1.430, 1.074]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.126, -0.116]
object: {name: target, shape: {cylinder: [0.113, 0.200]}, start: [-1.168, -0.761]}
goal: {center: [0.771, -0.120], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.762, 0.4]}, pose: [0.180, 0.692]}
  - {shape: {box: [0.100, 0.997, 0.4]}, pose: [0.180, -0.575]}
movables:
  - {name: plug, shape: {box: [0.100, 0.327, 0.200]}, start: [0.180, 0.117]}   # bar
  - {name: guard1, shape: {box: [0.395, 0.395, 0.200]}, start: [-0.097, -0.324]}   # box
  - {name: guard2, shape: {box: [0.395, 0.395, 0.200]}, start: [-0.097, 0.558]}   # box
