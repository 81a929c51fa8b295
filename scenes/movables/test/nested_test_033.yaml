# nested_test_033: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000033: agent_radius=0.130 guards=1 doorway=0.419 guard=0.363
# feasible by reference: reference: 2 blocker(s) parked; plug to (1.28, -0.86); guard1 to (-0.10, 0.50)
name: nested_test_033
bounds: [-1.410, -1.070, 1.410, 1.070]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.116, 0.696]
object: {name: target, shape: {box: [0.270, 0.270, 0.200]}, start: [-1.106, -0.773]}
goal: {center: [0.743, -0.088], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.680, 0.4]}, pose: [0.160, 0.729]}
  - {shape: {box: [0.100, 1.039, 0.4]}, pose: [0.160, -0.550]}
movables:
  - {name: plug, shape: {box: [0.100, 0.359, 0.200]}, start: [0.160, 0.179]}   # bar
  - {name: guard1, shape: {box: [0.363, 0.363, 0.200]}, start: [-0.101, -0.262]}   # box
