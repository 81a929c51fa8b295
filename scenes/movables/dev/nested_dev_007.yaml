# nested_dev_007: movables dev problem of `regrasp scenes --family nested --set dev`.
# nested seed 7: agent_radius=0.110 guards=1 doorway=0.332 guard=0.350
# feasible by reference: reference: 1 blocker(s) parked; plug to (-0.52, 0.75)
name: nested_dev_007
bounds: [-1.370, -1.000, 1.370, 1.000]
robot: robots/disc_agent_r110.urdf
agent_start: [1.101, -0.129]
object: {name: target, shape: {cylinder: [0.075, 0.200]}, start: [1.064, -0.762]}
goal: {center: [-0.723, -0.430], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.821, 0.4]}, pose: [-0.120, -0.590]}
  - {shape: {box: [0.100, 0.847, 0.4]}, pose: [-0.120, 0.577]}
movables:
  - {name: plug, shape: {box: [0.100, 0.272, 0.200]}, start: [-0.120, -0.013]}   # bar
  - {name: guard1, shape: {box: [0.350, 0.350, 0.200]}, start: [0.135, 0.378]}   # box
