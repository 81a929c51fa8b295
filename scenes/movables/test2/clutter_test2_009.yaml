# clutter_test2_009: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000016: agent_radius=0.200 movables=11 room=4.578x3.575
# feasible by reference: reference: 6 blocker(s) parked; m5 to (0.14, -1.57); m4 to (0.14, -1.38); m10 to (0.45, -0.47); m6 to (0.09, -1.18); m7 to (-0.86, 0.93); m9 to (1.49, -0.33)
name: clutter_test2_009
bounds: [-2.289, -1.788, 2.289, 1.788]
robot: robots/disc_agent_r200.urdf
agent_start: [1.717, -1.433]
object: {name: target, shape: {cylinder: [0.169, 0.200]}, start: [1.966, 0.538]}
goal: {center: [-1.628, -1.055], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.193, 0.366, 0.200]}, start: [-1.028, -0.351]}   # box
  - {name: m2, shape: {box: [0.234, 0.293, 0.200]}, start: [0.864, -0.834]}   # box
  - {name: m3, shape: {box: [0.297, 0.168, 0.200]}, start: [-0.553, 1.576]}   # box
  - {name: m4, shape: {box: [0.279, 0.192, 0.200]}, start: [-1.822, -0.740]}   # box
  - {name: m5, shape: {box: [0.314, 0.086, 0.200]}, start: [1.382, 0.551]}   # bar
  - {name: m6, shape: {box: [0.643, 0.112, 0.200]}, start: [0.133, 0.623]}   # bar
  - {name: m7, shape: {compound: [{box: [0.354, 0.103, 0.200], pose: [0.000, -0.126]}, {box: [0.103, 0.251, 0.200], pose: [-0.126, 0.052]}]}, start: [-0.898, 0.288]}   # ell
  - {name: m8, shape: {compound: [{box: [0.438, 0.090, 0.200], pose: [0.000, 0.174]}, {box: [0.090, 0.348, 0.200], pose: [-0.174, -0.045]}]}, start: [-0.961, 1.111]}   # ell
  - {name: m9, shape: {compound: [{box: [0.466, 0.115, 0.200], pose: [0.000, -0.176]}, {box: [0.115, 0.351, 0.200], pose: [-0.176, 0.058]}]}, start: [1.493, 0.031]}   # ell
  - {name: m10, shape: {box: [0.137, 0.795, 0.200]}, start: [0.132, -0.111]}   # bar
  - {name: m11, shape: {compound: [{box: [0.354, 0.105, 0.200], pose: [0.000, 0.125]}, {box: [0.105, 0.249, 0.200], pose: [-0.125, -0.053]}]}, start: [-0.619, -1.245]}   # ell
