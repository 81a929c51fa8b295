# clutter_test2_007: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000011: agent_radius=0.160 movables=5 room=3.345x2.503
# feasible by reference: reference: 2 blocker(s) parked; m4 to (-1.41, -0.59); m2 to (-0.39, -0.53)
name: clutter_test2_007
bounds: [-1.673, -1.252, 1.673, 1.252]
robot: robots/disc_agent_r160.urdf
agent_start: [1.286, -0.335]
object: {name: target, shape: {box: [0.262, 0.262, 0.200]}, start: [1.290, 0.678]}
goal: {center: [-1.001, 0.531], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.129, 0.704, 0.200]}, start: [-0.649, -0.768]}   # bar
  - {name: m2, shape: {cylinder: [0.132, 0.200]}, start: [-1.070, 0.069]}   # cylinder
  - {name: m3, shape: {cylinder: [0.169, 0.200]}, start: [0.843, -0.293]}   # cylinder
  - {name: m4, shape: {cylinder: [0.181, 0.200]}, start: [-0.013, 0.974]}   # cylinder
  - {name: m5, shape: {box: [0.140, 0.320, 0.200]}, start: [0.168, -1.017]}   # bar
