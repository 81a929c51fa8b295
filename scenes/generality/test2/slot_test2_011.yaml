# slot_test2_011: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000011: agent_radius=0.230 shape=stick aspect=5 object=0.948x0.190 walls=2 clearance=0.037 gap=0.534 slot=0.250 wall_thickness=0.648
name: slot_test2_011
bounds: [-4.093, -1.310, 4.093, 1.310]
robot: robots/disc_agent_r230.urdf
agent_start: [-3.569, -0.291]
object:
  shape: {box: [0.948, 0.190, 0.200]}
  start: [-2.750, -0.887]
goal: {center: [2.763, 0.146], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.648, 0.335, 0.4]}, pose: [-1.399, -1.143]}
  - {shape: {box: [0.648, 1.335, 0.4]}, pose: [-1.399, -0.058]}
  - {shape: {box: [0.648, 0.722, 0.4]}, pose: [1.489, -0.949]}
  - {shape: {box: [0.648, 0.948, 0.4]}, pose: [1.489, 0.136]}
  - {shape: {box: [1.531, 0.100, 0.4]}, pose: [-3.328, 0.560]}
  - {shape: {box: [0.305, 0.100, 0.4]}, pose: [-1.875, 0.560]}
  - {shape: {box: [1.194, 0.100, 0.4]}, pose: [-0.478, 0.560]}
  - {shape: {box: [0.512, 0.100, 0.4]}, pose: [0.909, 0.560]}
  - {shape: {box: [0.269, 0.100, 0.4]}, pose: [1.947, 0.560]}
  - {shape: {box: [1.477, 0.100, 0.4]}, pose: [3.354, 0.560]}
