# nested_test2_007: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000010: agent_radius=0.180 guards=1 doorway=0.476 guard=0.328
# feasible by reference: reference: 1 blocker(s) parked; plug to (-0.56, -0.04)
name: nested_test2_007
bounds: [-1.570, -1.198, 1.570, 1.198]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.225, -0.193]
object: {name: target, shape: {cylinder: [0.115, 0.200]}, start: [-1.241, 0.591]}
goal: {center: [1.097, 0.257], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.999, 0.4]}, pose: [0.200, 0.698]}
  - {shape: {box: [0.100, 0.921, 0.4]}, pose: [0.200, -0.738]}
movables:
  - {name: plug, shape: {box: [0.100, 0.416, 0.200]}, start: [0.200, -0.039]}   # bar
  - {name: guard1, shape: {box: [0.328, 0.328, 0.200]}, start: [-0.044, -0.491]}   # box
