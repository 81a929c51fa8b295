# doorways_test2_038: movables test2 problem of `regrasp scenes --family doorways --set test2`.
# doorways seed 2000038: agent_radius=0.240 doors=2 doorway=0.624 room=1.960x2.584
# feasible by construction: each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway (D = 2r + 0.10..0.16 m) with the agent behind it
name: doorways_test2_038
bounds: [-3.040, -1.292, 3.040, 1.292]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.453, 0.453]
object: {name: target, shape: {cylinder: [0.155, 0.200]}, start: [-2.372, -0.912]}
goal: {center: [1.681, -0.564], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.647, 0.4]}, pose: [-1.030, 0.968]}
  - {shape: {box: [0.100, 1.313, 0.4]}, pose: [-1.030, -0.636]}
  - {shape: {box: [0.100, 1.097, 0.4]}, pose: [1.030, 0.743]}
  - {shape: {box: [0.100, 0.863, 0.4]}, pose: [1.030, -0.860]}
movables:
  - {name: plug1, shape: {box: [0.100, 0.824, 0.200]}, start: [-0.900, 0.333]}   # bar
  - {name: plug2, shape: {box: [0.100, 0.564, 0.200]}, start: [1.030, -0.117]}   # bar
