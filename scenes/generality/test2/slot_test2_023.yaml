# slot_test2_023: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000023: agent_radius=0.170 shape=stick aspect=4 object=0.554x0.139 walls=3 clearance=0.025 gap=0.390 slot=0.199 wall_thickness=0.254
name: slot_test2_023
bounds: [-4.006, -0.985, 4.006, 0.985]
robot: robots/disc_agent_r170.urdf
agent_start: [-3.774, -0.568]
object:
  shape: {box: [0.554, 0.139, 0.200]}
  start: [-3.138, -0.632]
goal: {center: [2.747, -0.724], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.254, 0.817, 0.4]}, pose: [-1.919, -0.577]}
  - {shape: {box: [0.254, 0.395, 0.4]}, pose: [-1.919, 0.228]}
  - {shape: {box: [0.254, 0.686, 0.4]}, pose: [0.135, -0.642]}
  - {shape: {box: [0.254, 0.525, 0.4]}, pose: [0.135, 0.163]}
  - {shape: {box: [0.254, 0.309, 0.4]}, pose: [2.059, -0.830]}
  - {shape: {box: [0.254, 0.902, 0.4]}, pose: [2.059, -0.026]}
  - {shape: {box: [0.371, 0.100, 0.4]}, pose: [-3.821, 0.375]}
  - {shape: {box: [1.199, 0.100, 0.4]}, pose: [-2.646, 0.375]}
  - {shape: {box: [0.411, 0.100, 0.4]}, pose: [-1.587, 0.375]}
  - {shape: {box: [0.999, 0.100, 0.4]}, pose: [-0.492, 0.375]}
  - {shape: {box: [0.673, 0.100, 0.4]}, pose: [0.598, 0.375]}
  - {shape: {box: [0.607, 0.100, 0.4]}, pose: [1.628, 0.375]}
  - {shape: {box: [0.329, 0.100, 0.4]}, pose: [2.351, 0.375]}
  - {shape: {box: [1.101, 0.100, 0.4]}, pose: [3.455, 0.375]}
