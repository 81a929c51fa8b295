# nested_test2_035: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000039: agent_radius=0.130 guards=2 doorway=0.397 guard=0.329
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.20, 0.87); guard2 to (-1.08, -0.34)
name: nested_test2_035
bounds: [-1.410, -1.059, 1.410, 1.059]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.118, 0.143]
object: {name: target, shape: {box: [0.214, 0.214, 0.200]}, start: [-1.058, -0.677]}
goal: {center: [0.736, -0.075], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.852, 0.4]}, pose: [0.160, -0.633]}
  - {shape: {box: [0.100, 0.869, 0.4]}, pose: [0.160, 0.624]}
movables:
  - {name: plug, shape: {box: [0.100, 0.337, 0.200]}, start: [0.160, -0.008]}   # bar
  - {name: guard1, shape: {box: [0.329, 0.329, 0.200]}, start: [-0.084, 0.405]}   # box
  - {name: guard2, shape: {box: [0.329, 0.329, 0.200]}, start: [-0.084, -0.422]}   # box
