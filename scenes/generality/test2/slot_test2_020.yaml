# slot_test2_020: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000020: agent_radius=0.130 shape=stick aspect=3 object=0.390x0.130 walls=3 clearance=0.019 gap=0.298 slot=0.190 wall_thickness=0.090
name: slot_test2_020
bounds: [-3.125, -0.935, 3.125, 0.935]
robot: robots/disc_agent_r130.urdf
agent_start: [-2.276, -0.344]
object:
  shape: {box: [0.390, 0.130, 0.200]}
  start: [-1.931, -0.118]
goal: {center: [2.005, -0.526], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.090, 0.150, 0.4]}, pose: [-1.460, -0.860]}
  - {shape: {box: [0.090, 1.050, 0.4]}, pose: [-1.460, -0.070]}
  - {shape: {box: [0.090, 0.375, 0.4]}, pose: [-0.050, -0.748]}
  - {shape: {box: [0.090, 0.825, 0.4]}, pose: [-0.050, 0.042]}
  - {shape: {box: [0.090, 0.336, 0.4]}, pose: [1.640, -0.767]}
  - {shape: {box: [0.090, 0.864, 0.4]}, pose: [1.640, 0.023]}
  - {shape: {box: [0.610, 0.100, 0.4]}, pose: [-2.820, 0.405]}
  - {shape: {box: [0.712, 0.100, 0.4]}, pose: [-1.861, 0.405]}
  - {shape: {box: [0.222, 0.100, 0.4]}, pose: [-1.304, 0.405]}
  - {shape: {box: [0.800, 0.100, 0.4]}, pose: [-0.495, 0.405]}
  - {shape: {box: [1.164, 0.100, 0.4]}, pose: [0.577, 0.405]}
  - {shape: {box: [0.138, 0.100, 0.4]}, pose: [1.526, 0.405]}
  - {shape: {box: [0.110, 0.100, 0.4]}, pose: [1.740, 0.405]}
  - {shape: {box: [1.032, 0.100, 0.4]}, pose: [2.609, 0.405]}
