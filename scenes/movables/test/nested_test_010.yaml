# nested_test_010: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000010: agent_radius=0.110 guards=1 doorway=0.336 guard=0.312
# feasible by reference: reference: 1 blocker(s) parked; plug to (-0.04, -0.61)
name: nested_test_010
bounds: [-1.370, -1.000, 1.370, 1.000]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.060, -0.635]
object: {name: target, shape: {box: [0.201, 0.201, 0.200]}, start: [-1.117, 0.177]}
goal: {center: [0.794, 0.181], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.977, 0.4]}, pose: [0.120, -0.512]}
  - {shape: {box: [0.100, 0.687, 0.4]}, pose: [0.120, 0.656]}
movables:
  - {name: plug, shape: {box: [0.100, 0.276, 0.200]}, start: [0.120, 0.145]}   # bar
  - {name: guard1, shape: {box: [0.312, 0.312, 0.200]}, start: [-0.116, 0.519]}   # box
