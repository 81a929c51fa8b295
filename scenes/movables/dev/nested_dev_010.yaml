# nested_dev_010: movables dev problem of `regrasp scenes --family nested --set dev`.
# nested seed 10: agent_radius=0.170 guards=2 doorway=0.441 guard=0.255
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.24, 0.42); guard2 to (-0.79, 0.98)
name: nested_dev_010
bounds: [-1.530, -1.161, 1.530, 1.161]
robot: robots/disc_agent_r170.urdf
agent_start: [1.059, 0.573]
object: {name: target, shape: {box: [0.253, 0.253, 0.200]}, start: [1.053, -0.443]}
goal: {center: [-0.956, 0.110], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.997, 0.4]}, pose: [-0.200, -0.662]}
  - {shape: {box: [0.100, 0.884, 0.4]}, pose: [-0.200, 0.719]}
movables:
  - {name: plug, shape: {box: [0.100, 0.381, 0.200]}, start: [-0.200, 0.056]}   # bar
  - {name: guard1, shape: {box: [0.255, 0.255, 0.200]}, start: [0.007, 0.454]}   # box
  - {name: guard2, shape: {box: [0.255, 0.255, 0.200]}, start: [0.007, -0.342]}   # box
