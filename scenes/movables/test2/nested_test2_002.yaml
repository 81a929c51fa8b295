# nested_test2_002: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000003: agent_radius=0.130 guards=1 doorway=0.406 guard=0.328
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.48, 0.15)
name: nested_test2_002
bounds: [-1.410, -1.063, 1.410, 1.063]
robot: robots/disc_agent_r130.urdf
agent_start: [1.072, 0.711]
object: {name: target, shape: {box: [0.186, 0.186, 0.200]}, start: [1.069, -0.316]}
goal: {center: [-0.715, -0.306], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.011, 0.4]}, pose: [-0.160, -0.558]}
  - {shape: {box: [0.100, 0.709, 0.4]}, pose: [-0.160, 0.709]}
movables:
  - {name: plug, shape: {box: [0.100, 0.346, 0.200]}, start: [-0.160, 0.151]}   # bar
  - {name: guard1, shape: {box: [0.328, 0.328, 0.200]}, start: [0.084, 0.568]}   # box
