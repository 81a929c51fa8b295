# clutter_dev_006: movables dev problem of `regrasp scenes --family clutter --set dev`.
# clutter seed 6: agent_radius=0.180 movables=20 room=3.144x3.297
# feasible by reference: reference: 6 blocker(s) parked; m6 to (-0.14, -0.89); m10 to (-0.52, 0.35); m12 to (-0.01, 0.40); m8 to (-0.22, 0.91); m4 to (-0.80, 0.40); m11 to (-0.88, -0.84)
name: clutter_dev_006
bounds: [-1.572, -1.649, 1.572, 1.649]
robot: robots/disc_agent_r180.urdf
agent_start: [1.171, -1.100]
object: {name: target, shape: {box: [0.283, 0.283, 0.200]}, start: [0.957, -0.148]}
goal: {center: [-1.086, 0.209], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.094, 0.200]}, start: [-1.242, 1.026]}   # cylinder
  - {name: m2, shape: {box: [0.746, 0.083, 0.200]}, start: [0.547, 1.385]}   # bar
  - {name: m3, shape: {box: [0.152, 0.344, 0.200]}, start: [0.072, -1.449]}   # box
  - {name: m4, shape: {box: [0.207, 0.234, 0.200]}, start: [-0.795, 0.199]}   # box
  - {name: m5, shape: {cylinder: [0.140, 0.200]}, start: [-0.386, -1.248]}   # cylinder
  - {name: m6, shape: {cylinder: [0.186, 0.200]}, start: [-0.144, -0.853]}   # cylinder
  - {name: m7, shape: {cylinder: [0.151, 0.200]}, start: [-1.013, -1.368]}   # cylinder
  - {name: m8, shape: {box: [0.172, 0.227, 0.200]}, start: [-0.856, -0.166]}   # box
  - {name: m9, shape: {box: [0.199, 0.230, 0.200]}, start: [-1.195, -1.036]}   # box
  - {name: m10, shape: {box: [0.085, 0.658, 0.200]}, start: [-0.440, -0.367]}   # bar
  - {name: m11, shape: {box: [0.372, 0.250, 0.200]}, start: [-0.924, -0.524]}   # box
  - {name: m12, shape: {box: [0.088, 0.732, 0.200]}, start: [-0.007, 0.240]}   # bar
  - {name: m13, shape: {compound: [{box: [0.368, 0.092, 0.200], pose: [-0.000, -0.138]}, {box: [0.092, 0.276, 0.200], pose: [0.138, 0.046]}]}, start: [-0.128, 1.388]}   # ell
  - {name: m14, shape: {box: [0.123, 0.378, 0.200]}, start: [-0.739, 1.308]}   # bar
  - {name: m15, shape: {box: [0.153, 0.355, 0.200]}, start: [1.078, 1.382]}   # box
  - {name: m16, shape: {cylinder: [0.153, 0.200]}, start: [0.324, -1.052]}   # cylinder
  - {name: m17, shape: {compound: [{box: [0.474, 0.109, 0.200], pose: [0.000, -0.183]}, {box: [0.109, 0.365, 0.200], pose: [-0.183, 0.055]}]}, start: [0.740, 0.288]}   # ell
  - {name: m18, shape: {cylinder: [0.171, 0.200]}, start: [-1.206, 1.348]}   # cylinder
  - {name: m19, shape: {box: [0.354, 0.308, 0.200]}, start: [1.369, -0.534]}   # box
  - {name: m20, shape: {box: [0.545, 0.099, 0.200]}, start: [1.261, -1.441]}   # bar
