# nested_test2_010: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000013: agent_radius=0.170 guards=2 doorway=0.446 guard=0.363
# feasible by reference: reference: 2 blocker(s) parked; plug to (1.48, 0.97); guard1 to (-1.22, -0.49)
name: nested_test2_010
bounds: [-1.530, -1.163, 1.530, 1.163]
robot: robots/disc_agent_r170.urdf
agent_start: [-1.156, 0.622]
object: {name: target, shape: {cylinder: [0.125, 0.200]}, start: [-1.176, -0.840]}
goal: {center: [0.773, -0.075], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.971, 0.4]}, pose: [0.200, 0.678]}
  - {shape: {box: [0.100, 0.909, 0.4]}, pose: [0.200, -0.709]}
movables:
  - {name: plug, shape: {box: [0.100, 0.386, 0.200]}, start: [0.200, -0.031]}   # bar
  - {name: guard1, shape: {box: [0.363, 0.363, 0.200]}, start: [-0.061, -0.486]}   # box
  - {name: guard2, shape: {box: [0.363, 0.363, 0.200]}, start: [-0.061, 0.424]}   # box
