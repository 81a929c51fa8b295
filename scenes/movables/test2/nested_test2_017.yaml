# nested_test2_017: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000020: agent_radius=0.220 guards=1 doorway=0.547 guard=0.317
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.28, 0.61)
name: nested_test2_017
bounds: [-1.730, -1.314, 1.730, 1.314]
robot: robots/disc_agent_r220.urdf
agent_start: [1.366, 0.794]
object: {name: target, shape: {cylinder: [0.176, 0.200]}, start: [1.258, -0.356]}
goal: {center: [-0.865, -0.689], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.166, 0.4]}, pose: [-0.200, -0.730]}
  - {shape: {box: [0.100, 0.913, 0.4]}, pose: [-0.200, 0.857]}
movables:
  - {name: plug, shape: {box: [0.100, 0.487, 0.200]}, start: [-0.200, 0.127]}   # bar
  - {name: guard1, shape: {box: [0.317, 0.317, 0.200]}, start: [0.039, 0.609]}   # box
