# nested_test_040: movables test problem of `regrasp scenes --family nested --set test`.
# nested seed 1000040: agent_radius=0.250 guards=2 doorway=0.634 guard=0.274
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.24, -0.58); guard2 to (1.70, -1.16)
name: nested_test_040
bounds: [-1.850, -1.417, 1.850, 1.417]
robot: robots/disc_agent_r250.urdf
agent_start: [-1.387, -0.350]
object: {name: target, shape: {cylinder: [0.150, 0.200]}, start: [-1.423, 0.583]}
goal: {center: [0.779, 0.441], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.202, 0.4]}, pose: [0.200, 0.816]}
  - {shape: {box: [0.100, 0.998, 0.4]}, pose: [0.200, -0.918]}
movables:
  - {name: plug, shape: {box: [0.100, 0.574, 0.200]}, start: [0.200, -0.102]}   # bar
  - {name: guard1, shape: {box: [0.274, 0.274, 0.200]}, start: [-0.017, -0.606]}   # box
  - {name: guard2, shape: {box: [0.274, 0.274, 0.200]}, start: [-0.017, 0.402]}   # box
