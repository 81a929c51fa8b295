# nested_test2_026: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000030: agent_radius=0.200 guards=2 doorway=0.545 guard=0.275
# feasible by reference: reference: 2 blocker(s) parked; plug to (0.24, -0.33); guard2 to (0.10, 1.09)
name: nested_test2_026
bounds: [-1.650, -1.273, 1.650, 1.273]
robot: robots/disc_agent_r200.urdf
agent_start: [1.157, -0.658]
object: {name: target, shape: {box: [0.339, 0.339, 0.200]}, start: [1.224, 0.696]}
goal: {center: [-1.091, -0.522], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.889, 0.4]}, pose: [-0.200, 0.828]}
  - {shape: {box: [0.100, 1.111, 0.4]}, pose: [-0.200, -0.717]}
movables:
  - {name: plug, shape: {box: [0.100, 0.485, 0.200]}, start: [-0.200, 0.111]}   # bar
  - {name: guard1, shape: {box: [0.275, 0.275, 0.200]}, start: [0.017, -0.349]}   # box
  - {name: guard2, shape: {box: [0.275, 0.275, 0.200]}, start: [0.017, 0.571]}   # box
