# nested_dev_003: movables dev problem of `regrasp scenes --family nested --set dev`.
# nested seed 3: agent_radius=0.140 guards=1 doorway=0.411 guard=0.272
# feasible by reference: reference: 1 blocker(s) parked; plug to (0.66, 0.80)
name: nested_dev_003
bounds: [-1.430, -1.086, 1.430, 1.086]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.098, -0.378]
object: {name: target, shape: {cylinder: [0.121, 0.200]}, start: [-1.136, 0.055]}
goal: {center: [0.889, -0.555], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.075, 0.4]}, pose: [0.180, 0.548]}
  - {shape: {box: [0.100, 0.685, 0.4]}, pose: [0.180, -0.743]}
movables:
  - {name: plug, shape: {box: [0.100, 0.351, 0.200]}, start: [0.180, -0.195]}   # bar
  - {name: guard1, shape: {box: [0.272, 0.272, 0.200]}, start: [-0.036, -0.587]}   # box
