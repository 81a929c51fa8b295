# nested_test2_006: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000008: agent_radius=0.240 guards=1 doorway=0.622 guard=0.378
# feasible by reference: reference: 2 blocker(s) parked; plug to (-0.04, 0.66); guard1 to (0.35, 0.51)
name: nested_test2_006
bounds: [-1.810, -1.391, 1.810, 1.391]
robot: robots/disc_agent_r240.urdf
agent_start: [1.435, 0.187]
object: {name: target, shape: {cylinder: [0.174, 0.200]}, start: [1.439, -0.972]}
goal: {center: [-0.854, -0.158], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.945, 0.4]}, pose: [-0.200, 0.918]}
  - {shape: {box: [0.100, 1.215, 0.4]}, pose: [-0.200, -0.784]}
movables:
  - {name: plug, shape: {box: [0.100, 0.562, 0.200]}, start: [-0.200, 0.135]}   # bar
  - {name: guard1, shape: {box: [0.378, 0.378, 0.200]}, start: [0.069, -0.415]}   # box
