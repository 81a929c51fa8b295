# nested_test2_015: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000018: agent_radius=0.130 guards=2 doorway=0.375 guard=0.358
# feasible by reference: reference: 2 blocker(s) parked; plug to (1.32, -0.85); guard1 to (-0.10, -0.63)
name: nested_test2_015
bounds: [-1.410, -1.048, 1.410, 1.048]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.119, 0.324]
object: {name: target, shape: {cylinder: [0.089, 0.200]}, start: [-1.064, -0.263]}
goal: {center: [0.833, 0.525], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.835, 0.4]}, pose: [0.160, 0.630]}
  - {shape: {box: [0.100, 0.886, 0.4]}, pose: [0.160, -0.605]}
movables:
  - {name: plug, shape: {box: [0.100, 0.315, 0.200]}, start: [0.160, 0.026]}   # bar
  - {name: guard1, shape: {box: [0.358, 0.358, 0.200]}, start: [-0.099, -0.391]}   # box
  - {name: guard2, shape: {box: [0.358, 0.358, 0.200]}, start: [-0.099, 0.443]}   # box
