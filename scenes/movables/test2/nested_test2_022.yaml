# nested_test2_022: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000026: agent_radius=0.220 guards=1 doorway=0.586 guard=0.267
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.24, 0.35)
name: nested_test2_022
bounds: [-1.730, -1.333, 1.730, 1.333]
robot: robots/disc_agent_r220.urdf
agent_start: [1.231, 0.991]
object: {name: target, shape: {cylinder: [0.149, 0.200]}, start: [1.232, -0.983]}
goal: {center: [-1.132, 0.805], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.951, 0.4]}, pose: [-0.200, -0.857]}
  - {shape: {box: [0.100, 1.129, 0.4]}, pose: [-0.200, 0.768]}
movables:
  - {name: plug, shape: {box: [0.100, 0.526, 0.200]}, start: [-0.200, -0.089]}   # bar
  - {name: guard1, shape: {box: [0.267, 0.267, 0.200]}, start: [0.013, 0.388]}   # box
