# nested_dev_001: movables dev problem of `regrasp scenes --family nested --set dev`.
# nested seed 1: agent_radius=0.100 guards=2 doorway=0.333 guard=0.328
# feasible by reference: reference: 2 blocker(s) parked; plug to (1.30, 0.09); guard1 to (-0.14, -0.41)
name: nested_dev_001
bounds: [-1.350, -1.000, 1.350, 1.000]
robot: robots/disc_agent_r100.urdf
agent_start: [-1.083, 0.677]
object: {name: target, shape: {cylinder: [0.098, 0.200]}, start: [-1.017, -0.088]}
goal: {center: [0.692, -0.279], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.744, 0.4]}, pose: [0.100, 0.628]}
  - {shape: {box: [0.100, 0.923, 0.4]}, pose: [0.100, -0.538]}
movables:
  - {name: plug, shape: {box: [0.100, 0.273, 0.200]}, start: [0.100, 0.090]}   # bar
  - {name: guard1, shape: {box: [0.328, 0.328, 0.200]}, start: [-0.144, -0.291]}   # box
  - {name: guard2, shape: {box: [0.328, 0.328, 0.200]}, start: [-0.144, 0.470]}   # box
