# clutter_test_037: movables test problem of `regrasp scenes --family clutter --set test`.
# clutter seed 1000050: agent_radius=0.220 movables=13 room=4.950x3.527
# feasible by reference: reference: 2 blocker(s) parked; m2 to (-0.24, 0.08); m13 to (2.07, -0.36)
name: clutter_test_037
bounds: [-2.475, -1.764, 2.475, 1.764]
robot: robots/disc_agent_r220.urdf
agent_start: [-2.117, 1.217]
object: {name: target, shape: {cylinder: [0.101, 0.200]}, start: [-1.689, -1.340]}
goal: {center: [1.475, -1.264], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {cylinder: [0.085, 0.200]}, start: [1.652, -0.048]}   # cylinder
  - {name: m2, shape: {compound: [{box: [0.455, 0.097, 0.200], pose: [-0.000, -0.179]}, {box: [0.097, 0.358, 0.200], pose: [0.179, 0.049]}]}, start: [-2.242, -0.962]}   # ell
  - {name: m3, shape: {cylinder: [0.153, 0.200]}, start: [-0.677, 0.473]}   # cylinder
  - {name: m4, shape: {box: [0.271, 0.378, 0.200]}, start: [2.152, 1.493]}   # box
  - {name: m5, shape: {box: [0.608, 0.089, 0.200]}, start: [1.454, -0.292]}   # bar
  - {name: m6, shape: {compound: [{box: [0.328, 0.098, 0.200], pose: [0.000, 0.115]}, {box: [0.098, 0.230, 0.200], pose: [-0.115, -0.049]}]}, start: [0.633, -0.633]}   # ell
  - {name: m7, shape: {box: [0.384, 0.283, 0.200]}, start: [-1.118, 0.424]}   # box
  - {name: m8, shape: {cylinder: [0.163, 0.200]}, start: [2.080, 1.007]}   # cylinder
  - {name: m9, shape: {box: [0.323, 0.230, 0.200]}, start: [0.628, -0.031]}   # box
  - {name: m10, shape: {compound: [{box: [0.353, 0.110, 0.200], pose: [-0.000, 0.122]}, {box: [0.110, 0.243, 0.200], pose: [0.122, -0.055]}]}, start: [2.058, -1.491]}   # ell
  - {name: m11, shape: {compound: [{box: [0.348, 0.102, 0.200], pose: [-0.000, 0.123]}, {box: [0.102, 0.246, 0.200], pose: [0.123, -0.051]}]}, start: [0.869, 0.477]}   # ell
  - {name: m12, shape: {box: [0.308, 0.290, 0.200]}, start: [0.207, 1.525]}   # box
  - {name: m13, shape: {box: [0.482, 0.094, 0.200]}, start: [1.229, -1.596]}   # bar
