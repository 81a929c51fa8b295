# clutter_test_019: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000024: agent_radius=0.100 movables=18 room=3.223x3.193
# feasible by reference: reference: 2 blocker(s) parked; m16 to (0.56, 0.94); m1 to (0.03, 0.75)
name: clutter_test_019
bounds: [-1.612, -1.597, 1.612, 1.597]
robot: robots/disc_agent_r100.urdf
agent_start: [0.878, -0.917]
object: {name: target, shape: {cylinder: [0.133, 0.200]}, start: [0.906, 0.393]}
goal: {center: [-0.954, 0.662], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.196, 0.200]}, start: [-0.251, 0.467]}   # cylinder
  - {name: m2, shape: {box: [0.143, 0.762, 0.200]}, start: [-1.304, -0.133]}   # bar
  - {name: m3, shape: {box: [0.177, 0.211, 0.200]}, start: [-0.567, -0.471]}   # box
  - {name: m4, shape: {box: [0.311, 0.271, 0.200]}, start: [1.289, -0.513]}   # box
  - {name: m5, shape: {compound: [{box: [0.439, 0.086, 0.200], pose: [0.000, -0.177]}, {box: [0.086, 0.353, 0.200], pose: [-0.177, 0.043]}]}, start: [-0.703, -1.211]}   # ell
  - {name: m6, shape: {box: [0.784, 0.113, 0.200]}, start: [0.359, -1.162]}   # bar
  - {name: m7, shape: {box: [0.082, 0.794, 0.200]}, start: [-1.497, -0.480]}   # bar
  - {name: m8, shape: {box: [0.362, 0.149, 0.200]}, start: [0.162, -0.786]}   # bar
  - {name: m9, shape: {cylinder: [0.107, 0.200]}, start: [-1.225, -1.158]}   # cylinder
  - {name: m10, shape: {compound: [{box: [0.413, 0.095, 0.200], pose: [0.000, 0.159]}, {box: [0.095, 0.318, 0.200], pose: [-0.159, -0.048]}]}, start: [-1.269, 0.788]}   # ell
  - {name: m11, shape: {box: [0.302, 0.351, 0.200]}, start: [1.174, -0.105]}   # box
  - {name: m12, shape: {compound: [{box: [0.368, 0.083, 0.200], pose: [0.000, -0.143]}, {box: [0.083, 0.285, 0.200], pose: [-0.143, 0.042]}]}, start: [-0.218, -0.456]}   # ell
  - {name: m13, shape: {box: [0.136, 0.766, 0.200]}, start: [1.003, 1.153]}   # bar
  - {name: m14, shape: {cylinder: [0.184, 0.200]}, start: [-0.335, 0.950]}   # cylinder
  - {name: m15, shape: {box: [0.362, 0.195, 0.200]}, start: [0.222, 1.189]}   # box
  - {name: m16, shape: {box: [0.100, 0.728, 0.200]}, start: [0.557, 0.819]}   # bar
  - {name: m17, shape: {compound: [{box: [0.431, 0.107, 0.200], pose: [0.000, 0.162]}, {box: [0.107, 0.324, 0.200], pose: [-0.162, -0.054]}]}, start: [-0.898, 1.295]}   # ell
  - {name: m18, shape: {box: [0.329, 0.264, 0.200]}, start: [0.450, -0.381]}   # box
