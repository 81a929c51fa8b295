# clutter_test2_024: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000032: agent_radius=0.190 movables=6 room=3.079x2.804
# feasible by reference: reference: 4 blocker(s) parked; m6 to (0.75, -0.15); m4 to (-0.42, -0.24); m2 to (-0.12, 0.16); m1 to (0.30, 0.91)
name: clutter_test2_024
bounds: [-1.540, -1.402, 1.540, 1.402]
robot: robots/disc_agent_r190.urdf
agent_start: [1.130, -0.866]
object: {name: target, shape: {cylinder: [0.095, 0.200]}, start: [1.198, 0.722]}
goal: {center: [-0.873, -0.444], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.630, 0.087, 0.200]}, start: [0.301, 0.668]}   # bar
  - {name: m2, shape: {box: [0.768, 0.080, 0.200]}, start: [-0.118, 0.276]}   # bar
  - {name: m3, shape: {box: [0.279, 0.328, 0.200]}, start: [-0.071, -0.907]}   # box
  - {name: m4, shape: {cylinder: [0.112, 0.200]}, start: [-0.462, -0.237]}   # cylinder
  - {name: m5, shape: {box: [0.382, 0.188, 0.200]}, start: [-1.348, 0.806]}   # box
  - {name: m6, shape: {box: [0.359, 0.195, 0.200]}, start: [1.114, -0.148]}   # box
