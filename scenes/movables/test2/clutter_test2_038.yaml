# clutter_test2_038: movables test2 problem of `regrasp scenes --family clutter --set test2`.
# clutter seed 2000049: agent_radius=0.170 movables=6 room=4.151x3.894
# feasible by reference: reference: 1 blocker(s) parked; m6 to (-0.94, 0.89)
name: clutter_test2_038
bounds: [-2.076, -1.947, 2.076, 1.947]
robot: robots/disc_agent_r170.urdf
agent_start: [1.353, 0.816]
object: {name: target, shape: {cylinder: [0.158, 0.200]}, start: [1.346, -1.205]}
goal: {center: [-1.440, -0.447], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.532, 0.104, 0.200]}, start: [-0.986, 1.796]}   # bar
  - {name: m2, shape: {box: [0.148, 0.595, 0.200]}, start: [-0.126, 0.368]}   # bar
  - {name: m3, shape: {box: [0.109, 0.359, 0.200]}, start: [-1.232, 0.463]}   # bar
  - {name: m4, shape: {compound: [{box: [0.475, 0.102, 0.200], pose: [0.000, -0.187]}, {box: [0.102, 0.373, 0.200], pose: [-0.187, 0.051]}]}, start: [-0.450, 1.457]}   # ell
  - {name: m5, shape: {compound: [{box: [0.304, 0.088, 0.200], pose: [0.000, -0.108]}, {box: [0.088, 0.216, 0.200], pose: [-0.108, 0.044]}]}, start: [0.766, 1.204]}   # ell
  - {name: m6, shape: {compound: [{box: [0.404, 0.090, 0.200], pose: [-0.000, -0.157]}, {box: [0.090, 0.314, 0.200], pose: [0.157, 0.045]}]}, start: [-1.379, -1.466]}   # ell
