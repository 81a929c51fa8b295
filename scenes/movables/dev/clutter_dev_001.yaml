# clutter_dev_001: movables dev problem of `regrasp scenes --family clutter --set dev`.
# clutter seed 1: agent_radius=0.130 movables=16 room=4.729x3.537
# feasible by reference: reference: 4 blocker(s) parked; m16 to (-0.31, -1.18); m10 to (1.74, 1.50); m11 to (1.96, 0.51); m5 to (0.09, 1.44)
name: clutter_dev_001
bounds: [-2.365, -1.769, 2.365, 1.769]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.442, -1.364]
object: {name: target, shape: {box: [0.270, 0.270, 0.200]}, start: [-1.735, 0.675]}
goal: {center: [1.239, 0.288], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.310, 0.110, 0.200], pose: [-0.000, 0.100]}, {box: [0.110, 0.200, 0.200], pose: [0.100, -0.055]}]}, start: [1.684, -0.404]}   # ell
  - {name: m2, shape: {cylinder: [0.197, 0.200]}, start: [-0.272, 1.353]}   # cylinder
  - {name: m3, shape: {box: [0.129, 0.537, 0.200]}, start: [2.142, -0.573]}   # bar
  - {name: m4, shape: {box: [0.274, 0.328, 0.200]}, start: [-0.727, 1.009]}   # box
  - {name: m5, shape: {cylinder: [0.108, 0.200]}, start: [-1.315, 0.679]}   # cylinder
  - {name: m6, shape: {box: [0.179, 0.389, 0.200]}, start: [0.502, -1.136]}   # box
  - {name: m7, shape: {box: [0.084, 0.764, 0.200]}, start: [-0.601, -0.680]}   # bar
  - {name: m8, shape: {compound: [{box: [0.334, 0.103, 0.200], pose: [0.000, 0.116]}, {box: [0.103, 0.231, 0.200], pose: [-0.116, -0.052]}]}, start: [-0.220, -0.073]}   # ell
  - {name: m9, shape: {box: [0.253, 0.316, 0.200]}, start: [0.784, -0.858]}   # box
  - {name: m10, shape: {compound: [{box: [0.437, 0.113, 0.200], pose: [-0.000, 0.162]}, {box: [0.113, 0.324, 0.200], pose: [0.162, -0.057]}]}, start: [-0.057, 0.662]}   # ell
  - {name: m11, shape: {cylinder: [0.121, 0.200]}, start: [0.961, 0.506]}   # cylinder
  - {name: m12, shape: {box: [0.243, 0.181, 0.200]}, start: [0.483, 0.014]}   # box
  - {name: m13, shape: {cylinder: [0.142, 0.200]}, start: [-2.011, -0.371]}   # cylinder
  - {name: m14, shape: {cylinder: [0.125, 0.200]}, start: [-1.475, 1.013]}   # cylinder
  - {name: m15, shape: {box: [0.450, 0.099, 0.200]}, start: [1.645, 1.207]}   # bar
  - {name: m16, shape: {box: [0.459, 0.135, 0.200]}, start: [-1.350, 0.301]}   # bar
