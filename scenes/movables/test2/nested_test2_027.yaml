# nested_test2_027: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000031: agent_radius=0.130 guards=2 doorway=0.375 guard=0.323
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.60, -0.78); guard2 to (0.08, -0.82)
name: nested_test2_027
bounds: [-1.410, -1.048, 1.410, 1.048]
robot: robots/disc_agent_r130.urdf
agent_start: [1.076, -0.182]
object: {name: target, shape: {box: [0.229, 0.229, 0.200]}, start: [1.129, 0.580]}
goal: {center: [-0.901, 0.576], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.719, 0.4]}, pose: [-0.160, 0.688]}
  - {shape: {box: [0.100, 1.002, 0.4]}, pose: [-0.160, -0.547]}
movables:
  - {name: plug, shape: {box: [0.100, 0.315, 0.200]}, start: [-0.160, 0.141]}   # bar
  - {name: guard1, shape: {box: [0.323, 0.323, 0.200]}, start: [0.081, -0.257]}   # box
  - {name: guard2, shape: {box: [0.323, 0.323, 0.200]}, start: [0.081, 0.541]}   # box
