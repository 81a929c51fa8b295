# slot_test2_045: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000045: agent_radius=0.120 shape=stick aspect=4 object=0.546x0.137 walls=3 clearance=0.032 gap=0.304 slot=0.197 wall_thickness=0.246
name: slot_test2_045
bounds: [-3.384, -0.920, 3.384, 0.920]
robot: robots/disc_agent_r120.urdf
agent_start: [-3.137, -0.591]
object:
  shape: {box: [0.546, 0.137, 0.200]}
  start: [-2.448, -0.575]
goal: {center: [2.378, -0.040], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.246, 0.446, 0.4]}, pose: [-1.841, -0.697]}
  - {shape: {box: [0.246, 0.637, 0.4]}, pose: [-1.841, 0.041]}
  - {shape: {box: [0.246, 0.814, 0.4]}, pose: [-0.145, -0.513]}
  - {shape: {box: [0.246, 0.270, 0.4]}, pose: [-0.145, 0.225]}
  - {shape: {box: [0.246, 0.331, 0.4]}, pose: [1.541, -0.755]}
  - {shape: {box: [0.246, 0.753, 0.4]}, pose: [1.541, -0.016]}
  - {shape: {box: [0.295, 0.100, 0.4]}, pose: [-3.236, 0.310]}
  - {shape: {box: [0.821, 0.100, 0.4]}, pose: [-2.374, 0.310]}
  - {shape: {box: [0.300, 0.100, 0.4]}, pose: [-1.568, 0.310]}
  - {shape: {box: [0.846, 0.100, 0.4]}, pose: [-0.691, 0.310]}
  - {shape: {box: [0.840, 0.100, 0.4]}, pose: [0.398, 0.310]}
  - {shape: {box: [0.296, 0.100, 0.4]}, pose: [1.270, 0.310]}
  - {shape: {box: [0.298, 0.100, 0.4]}, pose: [1.813, 0.310]}
  - {shape: {box: [1.118, 0.100, 0.4]}, pose: [2.825, 0.310]}
