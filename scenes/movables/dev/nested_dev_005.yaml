# nested_dev_005: movables dev problem of `regrasp scenes --family nested --set dev`.
# nested seed 5: agent_radius=0.100 guards=1 doorway=0.307 guard=0.397
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.66, -0.69); guard1 to (-0.18, -0.77)
name: nested_dev_005
bounds: [-1.350, -1.000, 1.350, 1.000]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.085, 0.167]
object: {name: target, shape: {cylinder: [0.095, 0.200]}, start: [-1.115, -0.425]}
goal: {center: [0.831, 0.090], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.656, 0.4]}, pose: [0.100, 0.672]}
  - {shape: {box: [0.100, 1.038, 0.4]}, pose: [0.100, -0.481]}
movables:
  - {name: plug, shape: {box: [0.100, 0.247, 0.200]}, start: [0.100, 0.191]}   # bar
  - {name: guard1, shape: {box: [0.397, 0.397, 0.200]}, start: [-0.179, -0.211]}   # box
