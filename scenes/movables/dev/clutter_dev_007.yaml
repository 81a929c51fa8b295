# clutter_dev_007: movables dev problem of `regrasp scenes --family clutter --set dev`.
# clutter seed 7: agent_radius=0.220 movables=15 room=4.551x3.945
# feasible by reference: reference: 4 blocker(s) parked; m13 to (-0.11, -1.66); m8 to (0.72, 1.11); m2 to (-0.14, 1.14); m10 to (1.23, -1.80)
name: clutter_dev_007
bounds: [-2.276, -1.973, 2.276, 1.973]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.793, 1.462]
object: {name: target, shape: {box: [0.158, 0.158, 0.200]}, start: [-1.553, -0.402]}
goal: {center: [1.506, -0.815], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.214, 0.188, 0.200]}, start: [0.449, -1.403]}   # box
  - {name: m2, shape: {cylinder: [0.173, 0.200]}, start: [-0.256, 0.140]}   # cylinder
  - {name: m3, shape: {compound: [{box: [0.317, 0.096, 0.200], pose: [0.000, -0.111]}, {box: [0.096, 0.221, 0.200], pose: [-0.111, 0.048]}]}, start: [-0.443, 0.581]}   # ell
  - {name: m4, shape: {cylinder: [0.153, 0.200]}, start: [0.042, -0.678]}   # cylinder
  - {name: m5, shape: {box: [0.294, 0.301, 0.200]}, start: [-1.860, -1.699]}   # box
  - {name: m6, shape: {cylinder: [0.157, 0.200]}, start: [-0.563, -1.537]}   # cylinder
  - {name: m7, shape: {compound: [{box: [0.483, 0.103, 0.200], pose: [-0.000, -0.190]}, {box: [0.103, 0.380, 0.200], pose: [0.190, 0.052]}]}, start: [1.608, -1.562]}   # ell
  - {name: m8, shape: {compound: [{box: [0.301, 0.118, 0.200], pose: [-0.000, -0.092]}, {box: [0.118, 0.183, 0.200], pose: [0.092, 0.059]}]}, start: [0.719, -0.609]}   # ell
  - {name: m9, shape: {box: [0.348, 0.304, 0.200]}, start: [1.196, 0.358]}   # box
  - {name: m10, shape: {box: [0.188, 0.345, 0.200]}, start: [1.709, -0.600]}   # box
  - {name: m11, shape: {compound: [{box: [0.381, 0.117, 0.200], pose: [-0.000, 0.132]}, {box: [0.117, 0.264, 0.200], pose: [0.132, -0.059]}]}, start: [-0.776, 1.284]}   # ell
  - {name: m12, shape: {compound: [{box: [0.406, 0.108, 0.200], pose: [0.000, -0.149]}, {box: [0.108, 0.298, 0.200], pose: [-0.149, 0.054]}]}, start: [-0.850, 0.650]}   # ell
  - {name: m13, shape: {compound: [{box: [0.459, 0.101, 0.200], pose: [-0.000, 0.179]}, {box: [0.101, 0.358, 0.200], pose: [0.179, -0.051]}]}, start: [-1.835, 0.898]}   # ell
  - {name: m14, shape: {box: [0.384, 0.205, 0.200]}, start: [-1.483, -1.243]}   # box
  - {name: m15, shape: {compound: [{box: [0.377, 0.085, 0.200], pose: [-0.000, 0.146]}, {box: [0.085, 0.292, 0.200], pose: [0.146, -0.043]}]}, start: [-0.958, -1.126]}   # ell
