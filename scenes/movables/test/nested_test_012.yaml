# nested_test_012: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000012: agent_radius=0.160 guards=1 doorway=0.429 guard=0.382
# feasible by reference: reference: 1 blocker(s) parked; plug to (-0.72, 0.91)
name: nested_test_012
bounds: [-1.490, -1.135, 1.490, 1.135]
robot: robots/disc_agent_r160.urdf
agent_start: [1.203, 0.214]
object: {name: target, shape: {box: [0.197, 0.197, 0.200]}, start: [1.167, -0.278]}
goal: {center: [-0.844, -0.071], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.791, 0.4]}, pose: [-0.200, -0.739]}
  - {shape: {box: [0.100, 1.049, 0.4]}, pose: [-0.200, 0.610]}
movables:
  - {name: plug, shape: {box: [0.100, 0.369, 0.200]}, start: [-0.200, -0.129]}   # bar
  - {name: guard1, shape: {box: [0.382, 0.382, 0.200]}, start: [0.071, 0.327]}   # box
