# nested_dev_008: movables dev problem of `regrasp scenes --family nested --set dev`.
# nested seed 8: agent_radius=0.190 guards=1 doorway=0.529 guard=0.302
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.28, -0.47)
name: nested_dev_008
bounds: [-1.610, -1.245, 1.610, 1.245]
robot: robots/disc_agent_r190.urdf
agent_start: [1.186, -0.522]
object: {name: target, shape: {box: [0.327, 0.327, 0.200]}, start: [1.158, 0.422]}
goal: {center: [-0.703, -0.502], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.046, 0.4]}, pose: [-0.200, 0.722]}
  - {shape: {box: [0.100, 0.914, 0.4]}, pose: [-0.200, -0.787]}
movables:
  - {name: plug, shape: {box: [0.100, 0.469, 0.200]}, start: [-0.200, -0.066]}   # bar
  - {name: guard1, shape: {box: [0.302, 0.302, 0.200]}, start: [0.031, -0.532]}   # box
