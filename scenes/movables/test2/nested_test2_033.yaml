# nested_test2_033: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000037: agent_radius=0.130 guards=2 doorway=0.415 guard=0.352
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.60, 0.84); guard2 to (-0.10, 0.35)
name: nested_test2_033
bounds: [-1.410, -1.068, 1.410, 1.068]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.113, -0.642]
object: {name: target, shape: {box: [0.213, 0.213, 0.200]}, start: [-1.077, 0.000]}
goal: {center: [0.755, -0.149], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.024, 0.4]}, pose: [0.160, 0.556]}
  - {shape: {box: [0.100, 0.696, 0.4]}, pose: [0.160, -0.719]}
movables:
  - {name: plug, shape: {box: [0.100, 0.355, 0.200]}, start: [0.160, -0.164]}   # bar
  - {name: guard1, shape: {box: [0.352, 0.352, 0.200]}, start: [-0.096, -0.598]}   # box
  - {name: guard2, shape: {box: [0.352, 0.352, 0.200]}, start: [-0.096, 0.269]}   # box
