# doorways_test2_020: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000020: agent_radius=0.170 doors=2 doorway=0.496 room=1.680x2.176
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_020
bounds: [-2.620, -1.088, 2.620, 1.088]
robot: robots/disc_agent_r170.urdf
agent_start: [2.162, -0.655]
object: {name: target, shape: {cylinder: [0.134, 0.200]}, start: [2.035, 0.280]}
goal: {center: [-1.651, 0.043], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 1.015, 0.4]}, pose: [0.890, -0.581]}
  - {shape: {box: [0.100, 0.665, 0.4]}, pose: [0.890, 0.756]}
  - {shape: {box: [0.100, 0.901, 0.4]}, pose: [-0.890, -0.638]}
  - {shape: {box: [0.100, 0.779, 0.4]}, pose: [-0.890, 0.699]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.696, 0.200]}, start: [1.020, 0.175]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.696, 0.200]}, start: [-0.760, 0.061]}   # bar
