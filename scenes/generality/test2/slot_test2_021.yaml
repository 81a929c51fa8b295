# slot_test2_021: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000021: agent_radius=0.210 shape=stick aspect=3 object=0.927x0.309 walls=4 clearance=0.039 gap=0.498 slot=0.369 wall_thickness=0.627
name: slot_test2_021
bounds: [-7.064, -1.260, 7.064, 1.260]
robot: robots/disc_agent_r210.urdf
agent_start: [-5.919, -0.070]
object:
  shape: {box: [0.927, 0.309, 0.200]}
  start: [-6.040, -1.043]
goal: {center: [5.494, 0.220], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.627, 0.457, 0.4]}, pose: [-4.211, -1.032]}
  - {shape: {box: [0.627, 1.014, 0.4]}, pose: [-4.211, 0.073]}
  - {shape: {box: [0.627, 1.054, 0.4]}, pose: [-1.284, -0.733]}
  - {shape: {box: [0.627, 0.418, 0.4]}, pose: [-1.284, 0.371]}
  - {shape: {box: [0.627, 1.207, 0.4]}, pose: [1.564, -0.657]}
  - {shape: {box: [0.627, 0.265, 0.4]}, pose: [1.564, 0.448]}
  - {shape: {box: [0.627, 1.045, 0.4]}, pose: [4.521, -0.738]}
  - {shape: {box: [0.627, 0.427, 0.4]}, pose: [4.521, 0.367]}
  - {shape: {box: [0.455, 0.100, 0.4]}, pose: [-6.837, 0.530]}
  - {shape: {box: [1.587, 0.100, 0.4]}, pose: [-5.318, 0.530]}
  - {shape: {box: [0.829, 0.100, 0.4]}, pose: [-3.483, 0.530]}
  - {shape: {box: [0.973, 0.100, 0.4]}, pose: [-2.084, 0.530]}
  - {shape: {box: [0.274, 0.100, 0.4]}, pose: [-0.833, 0.530]}
  - {shape: {box: [1.448, 0.100, 0.4]}, pose: [0.526, 0.530]}
  - {shape: {box: [0.054, 0.100, 0.4]}, pose: [1.904, 0.530]}
  - {shape: {box: [1.778, 0.100, 0.4]}, pose: [3.318, 0.530]}
  - {shape: {box: [1.535, 0.100, 0.4]}, pose: [5.602, 0.530]}
  - {shape: {box: [0.197, 0.100, 0.4]}, pose: [6.965, 0.530]}
