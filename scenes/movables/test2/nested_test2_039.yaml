# nested_test2_039: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000043: agent_radius=0.190 guards=2 doorway=0.539 guard=0.392
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.76, -0.48); guard1 to (-0.08, 0.76)
name: nested_test2_039
bounds: [-1.610, -1.250, 1.610, 1.250]
robot: robots/disc_agent_r190.urdf
agent_start: [-1.248, -0.543]
object: {name: target, shape: {box: [0.345, 0.345, 0.200]}, start: [-1.263, 0.341]}
goal: {center: [0.826, 0.531], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.940, 0.4]}, pose: [0.200, -0.779]}
  - {shape: {box: [0.100, 1.020, 0.4]}, pose: [0.200, 0.740]}
movables:
  - {name: plug, shape: {box: [0.100, 0.479, 0.200]}, start: [0.200, -0.040]}   # bar
  - {name: guard1, shape: {box: [0.392, 0.392, 0.200]}, start: [-0.076, 0.476]}   # box
  - {name: guard2, shape: {box: [0.392, 0.392, 0.200]}, start: [-0.076, -0.556]}   # box
