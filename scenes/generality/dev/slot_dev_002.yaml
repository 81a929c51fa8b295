# slot_dev_002: generality dev problem of `regrasp scenes --family slot --set dev`.
# slot seed 2: agent_radius=0.190 shape=stick aspect=2 object=0.526x0.263 walls=3 clearance=0.036 gap=0.452 slot=0.323 wall_thickness=0.226
name: slot_dev_002
bounds: [-4.049, -1.480, 4.049, 1.480]
robot: robots/disc_agent_r190.urdf
agent_start: [-3.458, 0.076]
object:
  shape: {box: [0.526, 0.263, 0.200]}
  start: [-2.571, 0.152]
goal: {center: [3.499, 0.206], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.226, 0.785, 0.4]}, pose: [-1.996, -1.087]}
  - {shape: {box: [0.226, 1.001, 0.4]}, pose: [-1.996, 0.129]}
  - {shape: {box: [0.226, 1.375, 0.4]}, pose: [-0.090, -0.792]}
  - {shape: {box: [0.226, 0.411, 0.4]}, pose: [-0.090, 0.424]}
  - {shape: {box: [0.226, 0.992, 0.4]}, pose: [2.056, -0.984]}
  - {shape: {box: [0.226, 0.795, 0.4]}, pose: [2.056, 0.232]}
  - {shape: {box: [0.385, 0.100, 0.4]}, pose: [-3.856, 0.580]}
  - {shape: {box: [1.103, 0.100, 0.4]}, pose: [-2.660, 0.580]}
  - {shape: {box: [0.630, 0.100, 0.4]}, pose: [-1.568, 0.580]}
  - {shape: {box: [0.598, 0.100, 0.4]}, pose: [-0.502, 0.580]}
  - {shape: {box: [1.041, 0.100, 0.4]}, pose: [0.544, 0.580]}
  - {shape: {box: [0.427, 0.100, 0.4]}, pose: [1.730, 0.580]}
  - {shape: {box: [0.692, 0.100, 0.4]}, pose: [2.515, 0.580]}
  - {shape: {box: [0.736, 0.100, 0.4]}, pose: [3.681, 0.580]}
