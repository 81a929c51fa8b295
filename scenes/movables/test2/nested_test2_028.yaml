# nested_test2_028: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000032: agent_radius=0.190 guards=1 doorway=0.531 guard=0.306
# feasible by reference: reference: 1 blocker(s) parked; plug to (-0.28, -0.51)
name: nested_test2_028
bounds: [-1.610, -1.246, 1.610, 1.246]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.269, 0.101]
object: {name: target, shape: {cylinder: [0.124, 0.200]}, start: [-1.214, 0.835]}
goal: {center: [1.073, 0.248], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.134, 0.4]}, pose: [0.200, 0.678]}
  - {shape: {box: [0.100, 0.826, 0.4]}, pose: [0.200, -0.833]}
movables:
  - {name: plug, shape: {box: [0.100, 0.471, 0.200]}, start: [0.200, -0.154]}   # bar
  - {name: guard1, shape: {box: [0.306, 0.306, 0.200]}, start: [-0.033, -0.624]}   # box
