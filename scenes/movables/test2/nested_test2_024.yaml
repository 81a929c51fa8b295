# nested_test2_024: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000028: agent_radius=0.150 guards=1 doorway=0.430 guard=0.299
# feasible by reference: reference: 1 blocker(s) parked; plug to (1.40, -0.92)
name: nested_test2_024
bounds: [-1.450, -1.115, 1.450, 1.115]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.140, 0.714]
object: {name: target, shape: {box: [0.250, 0.250, 0.200]}, start: [-1.121, 0.058]}
goal: {center: [0.779, 0.647], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.903, 0.4]}, pose: [0.200, 0.664]}
  - {shape: {box: [0.100, 0.897, 0.4]}, pose: [0.200, -0.667]}
movables:
  - {name: plug, shape: {box: [0.100, 0.370, 0.200]}, start: [0.200, -0.003]}   # bar
  - {name: guard1, shape: {box: [0.299, 0.299, 0.200]}, start: [-0.029, -0.418]}   # box
