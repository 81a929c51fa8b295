# slot_test2_049: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000049: agent_radius=0.160 shape=stick aspect=4 object=0.645x0.161 walls=4 clearance=0.018 gap=0.356 slot=0.221 wall_thickness=0.345
name: slot_test2_049
bounds: [-5.100, -1.110, 5.100, 1.110]
robot: robots/disc_agent_r160.urdf
agent_start: [-4.361, -0.904]
object:
  shape: {box: [0.645, 0.161, 0.200]}
  start: [-4.029, -0.381]
goal: {center: [3.952, -0.409], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.345, 0.950, 0.4]}, pose: [-3.187, -0.635]}
  - {shape: {box: [0.345, 0.399, 0.4]}, pose: [-3.187, 0.260]}
  - {shape: {box: [0.345, 0.811, 0.4]}, pose: [-1.123, -0.704]}
  - {shape: {box: [0.345, 0.538, 0.4]}, pose: [-1.123, 0.191]}
  - {shape: {box: [0.345, 0.451, 0.4]}, pose: [0.932, -0.885]}
  - {shape: {box: [0.345, 0.898, 0.4]}, pose: [0.932, 0.011]}
  - {shape: {box: [0.345, 0.797, 0.4]}, pose: [2.938, -0.711]}
  - {shape: {box: [0.345, 0.552, 0.4]}, pose: [2.938, 0.184]}
  - {shape: {box: [0.588, 0.100, 0.4]}, pose: [-4.806, 0.410]}
  - {shape: {box: [0.796, 0.100, 0.4]}, pose: [-3.758, 0.410]}
  - {shape: {box: [0.517, 0.100, 0.4]}, pose: [-2.756, 0.410]}
  - {shape: {box: [0.847, 0.100, 0.4]}, pose: [-1.718, 0.410]}
  - {shape: {box: [0.668, 0.100, 0.4]}, pose: [-0.616, 0.410]}
  - {shape: {box: [0.686, 0.100, 0.4]}, pose: [0.417, 0.410]}
  - {shape: {box: [0.749, 0.100, 0.4]}, pose: [1.479, 0.410]}
  - {shape: {box: [0.555, 0.100, 0.4]}, pose: [2.487, 0.410]}
  - {shape: {box: [1.073, 0.100, 0.4]}, pose: [3.646, 0.410]}
  - {shape: {box: [0.561, 0.100, 0.4]}, pose: [4.819, 0.410]}
