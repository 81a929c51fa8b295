# nested_test2_012: movables test2 problem of `regrasp scenes --family nested --set test2`.
# nested seed 2000015: agent_radius=0.130 guards=1 doorway=0.392 guard=0.266
# feasible by reference: reference: 1 blocker(s) parked; plug to (-1.36, -0.68)
name: nested_test2_012
bounds: [-1.410, -1.056, 1.410, 1.056]
robot: robots/disc_agent_r130.urdf
agent_start: [0.999, 0.709]
object: {name: target, shape: {cylinder: [0.125, 0.200]}, start: [0.966, -0.380]}
goal: {center: [-0.688, 0.416], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.697, 0.4]}, pose: [-0.160, -0.708]}
  - {shape: {box: [0.100, 1.023, 0.4]}, pose: [-0.160, 0.545]}
movables:
  - {name: plug, shape: {box: [0.100, 0.332, 0.200]}, start: [-0.160, -0.163]}   # bar
  - {name: guard1, shape: {box: [0.266, 0.266, 0.200]}, start: [0.053, 0.216]}   # box
