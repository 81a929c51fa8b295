# nested_test2_019: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000023: agent_radius=0.190 guards=1 doorway=0.521 guard=0.338
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.60, -0.04)
name: nested_test2_019
bounds: [-1.610, -1.241, 1.610, 1.241]
robot: robots/disc_agent_r190.urdf
agent_start: [1.244, 0.169]
object: {name: target, shape: {cylinder: [0.119, 0.200]}, start: [1.269, -0.504]}
goal: {center: [-0.707, 0.710], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.899, 0.4]}, pose: [-0.200, -0.791]}
  - {shape: {box: [0.100, 1.060, 0.4]}, pose: [-0.200, 0.710]}
movables:
  - {name: plug, shape: {box: [0.100, 0.461, 0.200]}, start: [-0.200, -0.081]}   # bar
  - {name: guard1, shape: {box: [0.338, 0.338, 0.200]}, start: [0.049, 0.399]}   # box
