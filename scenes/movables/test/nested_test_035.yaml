# nested_test_035: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000035: agent_radius=0.180 guards=1 doorway=0.478 guard=0.268
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.04, -0.42); guard1 to (-0.91, 0.97)
name: nested_test_035
bounds: [-1.570, -1.199, 1.570, 1.199]
robot: robots/disc_agent_r180.urdf
agent_start: [1.231, -0.682]
object: {name: target, shape: {cylinder: [0.157, 0.200]}, start: [1.095, 0.797]}
goal: {center: [-0.908, -0.300], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.943, 0.4]}, pose: [-0.200, -0.728]}
  - {shape: {box: [0.100, 0.977, 0.4]}, pose: [-0.200, 0.710]}
movables:
  - {name: plug, shape: {box: [0.100, 0.418, 0.200]}, start: [-0.200, -0.017]}   # bar
  - {name: guard1, shape: {box: [0.268, 0.268, 0.200]}, start: [0.014, 0.406]}   # box
