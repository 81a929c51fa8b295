# clutter_test2_016: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000023: agent_radius=0.250 movables=5 room=3.640x3.921
# feasible by reference: reference: 2 blocker(s) parked; m1 to (-0.16, -0.63); m2 to (-0.70, -0.53)
name: clutter_test2_016
bounds: [-1.820, -1.961, 1.820, 1.961]
robot: robots/disc_agent_r250.urdf
agent_start: [1.403, 0.149]
object: {name: target, shape: {box: [0.318, 0.318, 0.200]}, start: [1.330, 1.307]}
goal: {center: [-0.923, 1.037], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.094, 0.490, 0.200]}, start: [-0.161, 0.767]}   # bar
  - {name: m2, shape: {box: [0.282, 0.322, 0.200]}, start: [-0.699, 1.073]}   # box
  - {name: m3, shape: {compound: [{box: [0.381, 0.093, 0.200], pose: [-0.000, -0.144]}, {box: [0.093, 0.288, 0.200], pose: [0.144, 0.047]}]}, start: [1.110, -1.658]}   # ell
  - {name: m4, shape: {box: [0.270, 0.344, 0.200]}, start: [-1.264, -1.057]}   # box
  - {name: m5, shape: {box: [0.447, 0.106, 0.200]}, start: [1.374, -0.397]}   # bar
