# nested_dev_009: movables dev problem of `regrasp scenes --family nested --set dev`.
# nested seed 9: agent_radius=0.170 guards=1 doorway=0.490 guard=0.373
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.04, -0.26); guard1 to (0.19, -0.94)
name: nested_dev_009
bounds: [-1.530, -1.185, 1.530, 1.185]
robot: robots/disc_agent_r170.urdf
agent_start: [1.180, 0.030]
object: {name: target, shape: {box: [0.247, 0.247, 0.200]}, start: [1.204, 0.606]}
goal: {center: [-0.789, -0.058], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.083, 0.4]}, pose: [-0.200, -0.644]}
  - {shape: {box: [0.100, 0.797, 0.4]}, pose: [-0.200, 0.787]}
movables:
  - {name: plug, shape: {box: [0.100, 0.430, 0.200]}, start: [-0.200, 0.143]}   # bar
  - {name: guard1, shape: {box: [0.373, 0.373, 0.200]}, start: [0.066, 0.625]}   # box
