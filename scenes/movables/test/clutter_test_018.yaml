# clutter_test_018: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000023: agent_radius=0.230 movables=16 room=3.743x3.762
# feasible by reference: reference: 2 blocker(s) parked; m3 to (1.19, 0.86); m6 to (1.04, -0.99)
name: clutter_test_018
bounds: [-1.872, -1.881, 1.872, 1.881]
robot: robots/disc_agent_r230.urdf
agent_start: [-1.515, 1.179]
object: {name: target, shape: {box: [0.207, 0.207, 0.200]}, start: [-1.160, -0.511]}
goal: {center: [1.248, 0.292], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.094, 0.775, 0.200]}, start: [-1.791, -0.900]}   # bar
  - {name: m2, shape: {cylinder: [0.098, 0.200]}, start: [1.650, -0.191]}   # cylinder
  - {name: m3, shape: {box: [0.230, 0.174, 0.200]}, start: [1.192, 0.662]}   # box
  - {name: m4, shape: {box: [0.145, 0.680, 0.200]}, start: [-1.727, 0.424]}   # bar
  - {name: m5, shape: {cylinder: [0.129, 0.200]}, start: [0.910, 1.019]}   # cylinder
  - {name: m6, shape: {box: [0.145, 0.703, 0.200]}, start: [1.039, -0.512]}   # bar
  - {name: m7, shape: {box: [0.319, 0.159, 0.200]}, start: [-1.337, -1.477]}   # box
  - {name: m8, shape: {box: [0.291, 0.308, 0.200]}, start: [1.327, -0.951]}   # box
  - {name: m9, shape: {box: [0.489, 0.113, 0.200]}, start: [0.678, 1.498]}   # bar
  - {name: m10, shape: {box: [0.246, 0.153, 0.200]}, start: [-0.212, -0.791]}   # box
  - {name: m11, shape: {box: [0.240, 0.333, 0.200]}, start: [0.652, -1.642]}   # box
  - {name: m12, shape: {cylinder: [0.195, 0.200]}, start: [-0.871, 1.546]}   # cylinder
  - {name: m13, shape: {compound: [{box: [0.458, 0.103, 0.200], pose: [-0.000, 0.178]}, {box: [0.103, 0.355, 0.200], pose: [0.178, -0.052]}]}, start: [-0.359, 1.354]}   # ell
  - {name: m14, shape: {cylinder: [0.112, 0.200]}, start: [-0.303, 0.407]}   # cylinder
  - {name: m15, shape: {box: [0.725, 0.131, 0.200]}, start: [1.474, 1.242]}   # bar
  - {name: m16, shape: {box: [0.289, 0.236, 0.200]}, start: [0.240, -1.296]}   # box
