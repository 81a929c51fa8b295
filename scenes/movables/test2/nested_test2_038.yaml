# nested_test2_038: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000042: agent_radius=0.150 guards=2 doorway=0.420 guard=0.309
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.28, -0.45); guard2 to (-0.03, 0.36)
name: nested_test2_038
bounds: [-1.450, -1.110, 1.450, 1.110]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.030, -0.408]
object: {name: target, shape: {box: [0.245, 0.245, 0.200]}, start: [-1.037, 0.015]}
goal: {center: [0.844, 0.362], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.032, 0.4]}, pose: [0.200, 0.594]}
  - {shape: {box: [0.100, 0.768, 0.4]}, pose: [0.200, -0.726]}
movables:
  - {name: plug, shape: {box: [0.100, 0.360, 0.200]}, start: [0.200, -0.132]}   # bar
  - {name: guard1, shape: {box: [0.309, 0.309, 0.200]}, start: [-0.034, -0.547]}   # box
  - {name: guard2, shape: {box: [0.309, 0.309, 0.200]}, start: [-0.034, 0.282]}   # box
