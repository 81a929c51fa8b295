# nested_test2_036: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000040: agent_radius=0.140 guards=1 doorway=0.418 guard=0.348
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.02, 0.52); guard1 to (0.07, -0.91)
name: nested_test2_036
bounds: [-1.430, -1.089, 1.430, 1.089]
robot: robots/disc_agent_r140.urdf
agent_start: [1.088, 0.214]
object: {name: target, shape: {cylinder: [0.143, 0.200]}, start: [1.129, -0.543]}
goal: {center: [-0.949, -0.117], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.720, 0.4]}, pose: [-0.180, 0.729]}
  - {shape: {box: [0.100, 1.040, 0.4]}, pose: [-0.180, -0.569]}
movables:
  - {name: plug, shape: {box: [0.100, 0.358, 0.200]}, start: [-0.180, 0.160]}   # bar
  - {name: guard1, shape: {box: [0.348, 0.348, 0.200]}, start: [0.074, -0.273]}   # box
