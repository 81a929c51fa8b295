# nested_test2_031: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000035: agent_radius=0.210 guards=1 doorway=0.547 guard=0.379
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.04, -0.95)
name: nested_test2_031
bounds: [-1.690, -1.294, 1.690, 1.294]
robot: robots/disc_agent_r210.urdf
agent_start: [-1.295, 0.466]
object: {name: target, shape: {box: [0.296, 0.296, 0.200]}, start: [-1.355, -0.479]}
goal: {center: [1.002, -0.157], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.833, 0.4]}, pose: [0.200, -0.877]}
  - {shape: {box: [0.100, 1.208, 0.4]}, pose: [0.200, 0.690]}
movables:
  - {name: plug, shape: {box: [0.100, 0.487, 0.200]}, start: [0.200, -0.188]}   # bar
  - {name: guard1, shape: {box: [0.379, 0.379, 0.200]}, start: [-0.069, 0.325]}   # box
