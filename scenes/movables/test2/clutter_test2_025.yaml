# clutter_test2_025: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000034: agent_radius=0.160 movables=8 room=3.897x3.796
# feasible by reference: reference: 0 blocker(s) parked
name: clutter_test2_025
bounds: [-1.949, -1.898, 1.949, 1.898]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.415, -1.498]
object: {name: target, shape: {cylinder: [0.136, 0.200]}, start: [-1.474, -0.859]}
goal: {center: [1.251, -0.276], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.131, 0.645, 0.200]}, start: [-0.434, -0.355]}   # bar
  - {name: m2, shape: {box: [0.367, 0.298, 0.200]}, start: [1.145, 0.264]}   # box
  - {name: m3, shape: {box: [0.216, 0.344, 0.200]}, start: [1.436, 1.541]}   # box
  - {name: m4, shape: {box: [0.632, 0.137, 0.200]}, start: [1.612, 0.706]}   # bar
  - {name: m5, shape: {box: [0.137, 0.418, 0.200]}, start: [1.171, 1.154]}   # bar
  - {name: m6, shape: {box: [0.335, 0.179, 0.200]}, start: [-0.775, 1.765]}   # box
  - {name: m7, shape: {box: [0.302, 0.105, 0.200]}, start: [-0.126, 0.094]}   # bar
  - {name: m8, shape: {box: [0.571, 0.095, 0.200]}, start: [-1.232, 1.449]}   # bar
