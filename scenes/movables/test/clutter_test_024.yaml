# clutter_test_024: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000031: agent_radius=0.180 movables=9 room=4.700x3.096
# feasible by reference: reference: 3 blocker(s) parked; m5 to (0.19, -0.35); m2 to (0.20, -0.54); m9 to (0.18, -1.30)
name: clutter_test_024
bounds: [-2.350, -1.548, 2.350, 1.548]
robot: robots/disc_agent_r180.urdf
agent_start: [1.551, -1.019]
object: {name: target, shape: {cylinder: [0.137, 0.200]}, start: [1.345, 1.082]}
goal: {center: [-1.823, -0.526], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.169, 0.200]}, start: [-1.214, -1.168]}   # cylinder
  - {name: m2, shape: {box: [0.359, 0.148, 0.200]}, start: [0.520, 1.220]}   # bar
  - {name: m3, shape: {box: [0.080, 0.587, 0.200]}, start: [1.116, -0.112]}   # bar
  - {name: m4, shape: {box: [0.390, 0.108, 0.200]}, start: [-0.194, 0.041]}   # bar
  - {name: m5, shape: {box: [0.348, 0.158, 0.200]}, start: [1.228, 0.730]}   # box
  - {name: m6, shape: {box: [0.349, 0.190, 0.200]}, start: [-1.036, -0.194]}   # box
  - {name: m7, shape: {compound: [{box: [0.427, 0.093, 0.200], pose: [0.000, -0.167]}, {box: [0.093, 0.334, 0.200], pose: [-0.167, 0.047]}]}, start: [-0.298, -0.313]}   # ell
  - {name: m8, shape: {box: [0.369, 0.366, 0.200]}, start: [-0.220, -0.873]}   # box
  - {name: m9, shape: {compound: [{box: [0.432, 0.110, 0.200], pose: [-0.000, 0.161]}, {box: [0.110, 0.322, 0.200], pose: [0.161, -0.055]}]}, start: [-2.102, -0.138]}   # ell
