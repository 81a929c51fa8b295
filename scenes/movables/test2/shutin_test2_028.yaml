# shutin_test2_028: movables test2 problem of `regrasp scenes --family shutin --set test2`.
# shutin seed 2000042: agent_radius=0.220 kind=closet closet=0.567 door=0.520 room=3.280x2.400
# feasible by construction: the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free beyond it) and walks out
name: shutin_test2_028
bounds: [-1.640, -1.200, 1.640, 1.200]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.356, 0.916]
object: {name: target, shape: {cylinder: [0.109, 0.200]}, start: [1.203, -0.363]}
goal: {center: [0.827, 0.328], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.100, 0.023, 0.4]}, pose: [-1.023, 1.188]}
  - {shape: {box: [0.100, 0.124, 0.4]}, pose: [-1.023, 0.595]}
  - {shape: {box: [0.567, 0.100, 0.4]}, pose: [-1.357, 0.583]}
movables:
  - {name: door, shape: {box: [0.100, 0.460, 0.200]}, start: [-1.023, 0.917]}   # bar
