# clutter_test2_033: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000042: agent_radius=0.140 movables=16 room=4.165x2.630
# feasible by reference: reference: 3 blocker(s) parked; m7 to (0.50, 0.21); m13 to (0.92, 0.15); m8 to (1.38, 0.15)
name: clutter_test2_033
bounds: [-2.083, -1.315, 2.083, 1.315]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.305, -0.916]
object: {name: target, shape: {box: [0.210, 0.210, 0.200]}, start: [-1.692, -0.874]}
goal: {center: [1.675, -0.699], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.173, 0.277, 0.200]}, start: [0.244, 0.241]}   # box
  - {name: m2, shape: {cylinder: [0.086, 0.200]}, start: [1.192, 1.120]}   # cylinder
  - {name: m3, shape: {compound: [{box: [0.399, 0.102, 0.200], pose: [-0.000, 0.149]}, {box: [0.102, 0.297, 0.200], pose: [0.149, -0.051]}]}, start: [-0.744, 0.592]}   # ell
  - {name: m4, shape: {box: [0.133, 0.533, 0.200]}, start: [-1.736, 0.494]}   # bar
  - {name: m5, shape: {compound: [{box: [0.364, 0.086, 0.200], pose: [0.000, -0.139]}, {box: [0.086, 0.278, 0.200], pose: [-0.139, 0.043]}]}, start: [1.582, 0.595]}   # ell
  - {name: m6, shape: {box: [0.092, 0.684, 0.200]}, start: [-1.368, 0.973]}   # bar
  - {name: m7, shape: {box: [0.235, 0.245, 0.200]}, start: [-0.418, -0.866]}   # box
  - {name: m8, shape: {compound: [{box: [0.354, 0.109, 0.200], pose: [0.000, 0.123]}, {box: [0.109, 0.245, 0.200], pose: [-0.123, -0.055]}]}, start: [0.257, -1.086]}   # ell
  - {name: m9, shape: {cylinder: [0.140, 0.200]}, start: [0.837, 0.612]}   # cylinder
  - {name: m10, shape: {box: [0.163, 0.262, 0.200]}, start: [-0.574, 1.063]}   # box
  - {name: m11, shape: {compound: [{box: [0.445, 0.085, 0.200], pose: [0.000, 0.180]}, {box: [0.085, 0.360, 0.200], pose: [-0.180, -0.043]}]}, start: [-0.837, -0.004]}   # ell
  - {name: m12, shape: {box: [0.257, 0.277, 0.200]}, start: [-1.305, -0.328]}   # box
  - {name: m13, shape: {box: [0.511, 0.123, 0.200]}, start: [-0.845, -0.813]}   # bar
  - {name: m14, shape: {box: [0.146, 0.650, 0.200]}, start: [-0.300, 0.293]}   # bar
  - {name: m15, shape: {compound: [{box: [0.402, 0.113, 0.200], pose: [0.000, -0.145]}, {box: [0.113, 0.289, 0.200], pose: [-0.145, 0.057]}]}, start: [0.096, -0.327]}   # ell
  - {name: m16, shape: {box: [0.134, 0.449, 0.200]}, start: [1.107, 0.471]}   # bar
