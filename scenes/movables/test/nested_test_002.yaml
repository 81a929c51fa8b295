# nested_test_002: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000002: agent_radius=0.210 guards=1 doorway=0.538 guard=0.333
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.32, 0.41)
name: nested_test_002
bounds: [-1.690, -1.289, 1.690, 1.289]
robot: robots/disc_agent_r210.urdf
agent_start: [1.269, 0.248]
object: {name: target, shape: {box: [0.316, 0.316, 0.200]}, start: [1.285, -0.519]}
goal: {center: [-1.187, -0.121], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.988, 0.4]}, pose: [-0.200, -0.795]}
  - {shape: {box: [0.100, 1.052, 0.4]}, pose: [-0.200, 0.763]}
movables:
  - {name: plug, shape: {box: [0.100, 0.478, 0.200]}, start: [-0.200, -0.032]}   # bar
  - {name: guard1, shape: {box: [0.333, 0.333, 0.200]}, start: [0.046, 0.454]}   # box
