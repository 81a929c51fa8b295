# nested_test2_016: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000019: agent_radius=0.180 guards=2 doorway=0.513 guard=0.337
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.32, 0.32); guard2 to (0.05, 1.01)
name: nested_test2_016
bounds: [-1.570, -1.217, 1.570, 1.217]
robot: robots/disc_agent_r180.urdf
agent_start: [1.196, 0.181]
object: {name: target, shape: {cylinder: [0.159, 0.200]}, start: [1.213, -0.779]}
goal: {center: [-1.033, 0.499], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.883, 0.4]}, pose: [-0.200, -0.775]}
  - {shape: {box: [0.100, 1.037, 0.4]}, pose: [-0.200, 0.698]}
movables:
  - {name: plug, shape: {box: [0.100, 0.453, 0.200]}, start: [-0.200, -0.077]}   # bar
  - {name: guard1, shape: {box: [0.337, 0.337, 0.200]}, start: [0.049, 0.398]}   # box
  - {name: guard2, shape: {box: [0.337, 0.337, 0.200]}, start: [0.049, -0.552]}   # box
