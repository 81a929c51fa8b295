# clutter_dev_005: movables dev problem of `regrasp scenes --family clutter --set dev`.
# clutter seed 5: agent_radius=0.130 movables=13 room=4.381x3.947
# feasible by reference: reference: 0 blocker(s) parked
name: clutter_dev_005
bounds: [-2.191, -1.974, 2.191, 1.974]
robot: robots/disc_agent_r130.urdf
agent_start: [1.345, 0.627]
object: {name: target, shape: {box: [0.220, 0.220, 0.200]}, start: [1.554, -0.419]}
goal: {center: [-1.620, 1.165], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.132, 0.200]}, start: [2.011, 0.139]}   # cylinder
  - {name: m2, shape: {box: [0.389, 0.303, 0.200]}, start: [-1.672, -1.297]}   # box
  - {name: m3, shape: {box: [0.289, 0.353, 0.200]}, start: [1.547, 1.733]}   # box
  - {name: m4, shape: {box: [0.238, 0.330, 0.200]}, start: [0.859, -1.628]}   # box
  - {name: m5, shape: {compound: [{box: [0.321, 0.105, 0.200], pose: [-0.000, 0.108]}, {box: [0.105, 0.216, 0.200], pose: [0.108, -0.053]}]}, start: [0.418, 0.700]}   # ell
  - {name: m6, shape: {box: [0.354, 0.189, 0.200]}, start: [1.609, -1.797]}   # box
  - {name: m7, shape: {box: [0.387, 0.185, 0.200]}, start: [1.926, 1.778]}   # box
  - {name: m8, shape: {cylinder: [0.147, 0.200]}, start: [0.872, 0.612]}   # cylinder
  - {name: m9, shape: {box: [0.337, 0.185, 0.200]}, start: [-1.952, -0.677]}   # box
  - {name: m10, shape: {box: [0.550, 0.090, 0.200]}, start: [0.716, 1.268]}   # bar
  - {name: m11, shape: {box: [0.200, 0.294, 0.200]}, start: [0.018, -1.166]}   # box
  - {name: m12, shape: {box: [0.649, 0.146, 0.200]}, start: [-0.304, 0.413]}   # bar
  - {name: m13, shape: {cylinder: [0.095, 0.200]}, start: [2.062, 0.635]}   # cylinder
