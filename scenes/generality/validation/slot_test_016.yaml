# slot_test_016: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000016: agent_radius=0.240 shape=stick aspect=4 object=0.906x0.227 walls=3 clearance=0.029 gap=0.538 slot=0.287 wall_thickness=0.606
name: slot_test_016
bounds: [-5.809, -1.580, 5.809, 1.580]
robot: robots/disc_agent_r240.urdf
agent_start: [-4.742, 0.209]
object:
  shape: {box: [0.906, 0.227, 0.200]}
  start: [-4.011, -0.161]
goal: {center: [4.818, 0.112], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.606, 0.338, 0.4]}, pose: [-3.056, -1.411]}
  - {shape: {box: [0.606, 1.555, 0.4]}, pose: [-3.056, -0.177]}
  - {shape: {box: [0.606, 0.680, 0.4]}, pose: [0.120, -1.240]}
  - {shape: {box: [0.606, 1.213, 0.4]}, pose: [0.120, -0.006]}
  - {shape: {box: [0.606, 0.845, 0.4]}, pose: [3.306, -1.158]}
  - {shape: {box: [0.606, 1.049, 0.4]}, pose: [3.306, 0.076]}
  - {shape: {box: [1.717, 0.100, 0.4]}, pose: [-4.950, 0.550]}
  - {shape: {box: [0.195, 0.100, 0.4]}, pose: [-3.456, 0.550]}
  - {shape: {box: [0.454, 0.100, 0.4]}, pose: [-2.526, 0.550]}
  - {shape: {box: [1.578, 0.100, 0.4]}, pose: [-0.972, 0.550]}
  - {shape: {box: [1.111, 0.100, 0.4]}, pose: [0.979, 0.550]}
  - {shape: {box: [0.931, 0.100, 0.4]}, pose: [2.537, 0.550]}
  - {shape: {box: [1.021, 0.100, 0.4]}, pose: [4.120, 0.550]}
  - {shape: {box: [0.641, 0.100, 0.4]}, pose: [5.489, 0.550]}
