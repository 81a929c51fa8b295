# clutter_dev_008: movables dev problem of `regrasp scenes --family clutter --set dev`.
# clutter seed 10: agent_radius=0.140 movables=18 room=4.975x3.065
# feasible by reference: reference: 3 blocker(s) parked; m13 to (-1.23, 0.72); m4 to (-0.14, 0.83); m9 to (-1.94, 0.74)
name: clutter_dev_008
bounds: [-2.488, -1.533, 2.488, 1.533]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.568, -1.172]
object: {name: target, shape: {box: [0.151, 0.151, 0.200]}, start: [-1.935, -0.357]}
goal: {center: [1.604, 0.569], size: [0.300, 0.300]}
obstacles:
movables:
  - {name: m1, shape: {box: [0.260, 0.206, 0.200]}, start: [-0.968, 0.982]}   # box
  - {name: m2, shape: {cylinder: [0.148, 0.200]}, start: [0.274, -0.028]}   # cylinder
  - {name: m3, shape: {compound: [{box: [0.353, 0.081, 0.200], pose: [0.000, 0.136]}, {box: [0.081, 0.272, 0.200], pose: [-0.136, -0.041]}]}, start: [-2.282, -0.952]}   # ell
  - {name: m4, shape: {compound: [{box: [0.465, 0.110, 0.200], pose: [0.000, -0.178]}, {box: [0.110, 0.355, 0.200], pose: [-0.178, 0.055]}]}, start: [-0.224, 0.026]}   # ell
  - {name: m5, shape: {box: [0.438, 0.099, 0.200]}, start: [-0.623, -1.350]}   # bar
  - {name: m6, shape: {cylinder: [0.149, 0.200]}, start: [-1.515, 1.106]}   # cylinder
  - {name: m7, shape: {cylinder: [0.131, 0.200]}, start: [1.556, 0.722]}   # cylinder
  - {name: m8, shape: {compound: [{box: [0.439, 0.093, 0.200], pose: [0.000, -0.173]}, {box: [0.093, 0.346, 0.200], pose: [-0.173, 0.047]}]}, start: [1.678, 1.144]}   # ell
  - {name: m9, shape: {compound: [{box: [0.416, 0.094, 0.200], pose: [0.000, -0.161]}, {box: [0.094, 0.322, 0.200], pose: [-0.161, 0.047]}]}, start: [0.940, -0.383]}   # ell
  - {name: m10, shape: {box: [0.081, 0.529, 0.200]}, start: [0.429, 0.549]}   # bar
  - {name: m11, shape: {box: [0.091, 0.402, 0.200]}, start: [-0.781, -1.031]}   # bar
  - {name: m12, shape: {cylinder: [0.121, 0.200]}, start: [0.444, -0.967]}   # cylinder
  - {name: m13, shape: {cylinder: [0.133, 0.200]}, start: [-0.309, -0.443]}   # cylinder
  - {name: m14, shape: {compound: [{box: [0.331, 0.116, 0.200], pose: [0.000, -0.108]}, {box: [0.116, 0.215, 0.200], pose: [-0.108, 0.058]}]}, start: [-0.873, 0.522]}   # ell
  - {name: m15, shape: {box: [0.688, 0.144, 0.200]}, start: [0.928, 0.113]}   # bar
  - {name: m16, shape: {box: [0.247, 0.330, 0.200]}, start: [1.986, -0.754]}   # box
  - {name: m17, shape: {cylinder: [0.112, 0.200]}, start: [2.237, 1.248]}   # cylinder
  - {name: m18, shape: {compound: [{box: [0.384, 0.110, 0.200], pose: [-0.000, 0.137]}, {box: [0.110, 0.274, 0.200], pose: [0.137, -0.055]}]}, start: [0.770, 1.162]}   # ell
