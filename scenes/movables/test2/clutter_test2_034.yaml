# clutter_test2_034: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000043: agent_radius=0.130 movables=12 room=3.204x3.837
# feasible by reference: reference: 3 blocker(s) parked; m3 to (-0.81, 1.40); m5 to (-0.11, 1.24); m10 to (0.36, 0.95)
name: clutter_test2_034
bounds: [-1.602, -1.919, 1.602, 1.919]
robot: robots/disc_agent_r130.urdf
agent_start: [-1.127, -0.669]
object: {name: target, shape: {box: [0.190, 0.190, 0.200]}, start: [-1.091, 0.193]}
goal: {center: [0.943, -0.198], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {compound: [{box: [0.421, 0.093, 0.200], pose: [-0.000, 0.164]}, {box: [0.093, 0.328, 0.200], pose: [0.164, -0.047]}]}, start: [0.291, 1.675]}   # ell
  - {name: m2, shape: {cylinder: [0.148, 0.200]}, start: [0.693, -0.719]}   # cylinder
  - {name: m3, shape: {box: [0.116, 0.353, 0.200]}, start: [-0.528, -0.124]}   # bar
  - {name: m4, shape: {box: [0.423, 0.120, 0.200]}, start: [1.217, 1.001]}   # bar
  - {name: m5, shape: {box: [0.611, 0.097, 0.200]}, start: [-0.308, 0.199]}   # bar
  - {name: m6, shape: {compound: [{box: [0.349, 0.099, 0.200], pose: [-0.000, 0.125]}, {box: [0.099, 0.250, 0.200], pose: [0.125, -0.050]}]}, start: [1.188, -0.360]}   # ell
  - {name: m7, shape: {cylinder: [0.167, 0.200]}, start: [-0.102, -1.624]}   # cylinder
  - {name: m8, shape: {box: [0.278, 0.367, 0.200]}, start: [-0.688, -1.476]}   # box
  - {name: m9, shape: {box: [0.375, 0.247, 0.200]}, start: [0.123, -0.724]}   # box
  - {name: m10, shape: {box: [0.191, 0.231, 0.200]}, start: [0.199, 0.109]}   # box
  - {name: m11, shape: {cylinder: [0.195, 0.200]}, start: [-1.377, -1.275]}   # cylinder
  - {name: m12, shape: {box: [0.281, 0.345, 0.200]}, start: [-0.478, -0.976]}   # box
