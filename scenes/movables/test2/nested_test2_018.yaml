# nested_test2_018: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000022: agent_radius=0.110 guards=1 doorway=0.347 guard=0.291
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.04, 0.70); guard1 to (0.27, 0.69)
name: nested_test2_018
bounds: [-1.370, -1.000, 1.370, 1.000]
robot: robots/disc_agent_r110.urdf
agent_start: [0.985, 0.024]
object: {name: target, shape: {cylinder: [0.094, 0.200]}, start: [1.134, -0.398]}
goal: {center: [-0.727, -0.407], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.925, 0.4]}, pose: [-0.120, 0.537]}
  - {shape: {box: [0.100, 0.728, 0.4]}, pose: [-0.120, -0.636]}
movables:
  - {name: plug, shape: {box: [0.100, 0.287, 0.200]}, start: [-0.120, -0.099]}   # bar
  - {name: guard1, shape: {box: [0.291, 0.291, 0.200]}, start: [0.105, -0.468]}   # box
