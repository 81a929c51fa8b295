# slot_test2_039: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000039: agent_radius=0.120 shape=stick aspect=5 object=0.425x0.085 walls=3 clearance=0.042 gap=0.324 slot=0.145 wall_thickness=0.125
name: slot_test2_039
bounds: [-3.117, -1.020, 3.117, 1.020]
robot: robots/disc_agent_r120.urdf
agent_start: [-2.208, -0.561]
object:
  shape: {box: [0.425, 0.085, 0.200]}
  start: [-2.165, -0.092]
goal: {center: [2.593, -0.325], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.125, 0.615, 0.4]}, pose: [-1.565, -0.713]}
  - {shape: {box: [0.125, 0.661, 0.4]}, pose: [-1.565, 0.070]}
  - {shape: {box: [0.125, 0.773, 0.4]}, pose: [0.040, -0.633]}
  - {shape: {box: [0.125, 0.502, 0.4]}, pose: [0.040, 0.149]}
  - {shape: {box: [0.125, 1.018, 0.4]}, pose: [1.625, -0.511]}
  - {shape: {box: [0.125, 0.258, 0.4]}, pose: [1.625, 0.271]}
  - {shape: {box: [0.404, 0.100, 0.4]}, pose: [-2.915, 0.350]}
  - {shape: {box: [0.762, 0.100, 0.4]}, pose: [-2.008, 0.350]}
  - {shape: {box: [0.744, 0.100, 0.4]}, pose: [-1.130, 0.350]}
  - {shape: {box: [0.412, 0.100, 0.4]}, pose: [-0.228, 0.350]}
  - {shape: {box: [0.545, 0.100, 0.4]}, pose: [0.375, 0.350]}
  - {shape: {box: [0.591, 0.100, 0.4]}, pose: [1.267, 0.350]}
  - {shape: {box: [0.522, 0.100, 0.4]}, pose: [1.949, 0.350]}
  - {shape: {box: [0.584, 0.100, 0.4]}, pose: [2.825, 0.350]}
