# nested_test2_011: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000014: agent_radius=0.190 guards=1 doorway=0.491 guard=0.369
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.04, -0.53); guard1 to (0.11, 0.91)
name: nested_test2_011
bounds: [-1.610, -1.226, 1.610, 1.226]
robot: robots/disc_agent_r190.urdf
agent_start: [1.245, -0.208]
object: {name: target, shape: {cylinder: [0.171, 0.200]}, start: [1.280, 0.494]}
goal: {center: [-0.782, 0.412], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.889, 0.4]}, pose: [-0.200, -0.781]}
  - {shape: {box: [0.100, 1.071, 0.4]}, pose: [-0.200, 0.690]}
movables:
  - {name: plug, shape: {box: [0.100, 0.431, 0.200]}, start: [-0.200, -0.091]}   # bar
  - {name: guard1, shape: {box: [0.369, 0.369, 0.200]}, start: [0.065, 0.389]}   # box
