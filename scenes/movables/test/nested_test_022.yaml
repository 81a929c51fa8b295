# nested_test_022: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000022: agent_radius=0.230 guards=2 doorway=0.570 guard=0.277
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.24, 0.46); guard2 to (0.94, 1.11)
name: nested_test_022
bounds: [-1.770, -1.345, 1.770, 1.345]
robot: robots/disc_agent_r230.urdf
agent_start: [-1.376, 0.454]
object: {name: target, shape: {box: [0.359, 0.359, 0.200]}, start: [-1.371, -0.391]}
goal: {center: [0.772, -0.871], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.041, 0.4]}, pose: [0.200, -0.824]}
  - {shape: {box: [0.100, 1.079, 0.4]}, pose: [0.200, 0.806]}
movables:
  - {name: plug, shape: {box: [0.100, 0.510, 0.200]}, start: [0.200, -0.019]}   # bar
  - {name: guard1, shape: {box: [0.277, 0.277, 0.200]}, start: [-0.019, 0.455]}   # box
  - {name: guard2, shape: {box: [0.277, 0.277, 0.200]}, start: [-0.019, -0.492]}   # box
