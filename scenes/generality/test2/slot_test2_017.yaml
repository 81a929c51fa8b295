# slot_test2_017: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000017: agent_radius=0.170 shape=stick aspect=3 object=0.633x0.211 walls=4 clearance=0.016 gap=0.372 slot=0.271 wall_thickness=0.333
name: slot_test2_017
bounds: [-5.431, -1.265, 5.431, 1.265]
robot: robots/disc_agent_r170.urdf
agent_start: [-4.266, -0.160]
object:
  shape: {box: [0.633, 0.211, 0.200]}
  start: [-4.177, -0.869]
goal: {center: [3.857, 0.145], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.333, 1.198, 0.4]}, pose: [-3.184, -0.666]}
  - {shape: {box: [0.333, 0.392, 0.4]}, pose: [-3.184, 0.399]}
  - {shape: {box: [0.333, 0.915, 0.4]}, pose: [-1.121, -0.808]}
  - {shape: {box: [0.333, 0.675, 0.4]}, pose: [-1.121, 0.258]}
  - {shape: {box: [0.333, 0.447, 0.4]}, pose: [1.132, -1.041]}
  - {shape: {box: [0.333, 1.142, 0.4]}, pose: [1.132, 0.024]}
  - {shape: {box: [0.333, 0.899, 0.4]}, pose: [3.174, -0.815]}
  - {shape: {box: [0.333, 0.690, 0.4]}, pose: [3.174, 0.250]}
  - {shape: {box: [0.135, 0.100, 0.4]}, pose: [-5.364, 0.545]}
  - {shape: {box: [1.573, 0.100, 0.4]}, pose: [-4.138, 0.545]}
  - {shape: {box: [0.458, 0.100, 0.4]}, pose: [-2.789, 0.545]}
  - {shape: {box: [0.900, 0.100, 0.4]}, pose: [-1.738, 0.545]}
  - {shape: {box: [0.869, 0.100, 0.4]}, pose: [-0.520, 0.545]}
  - {shape: {box: [0.679, 0.100, 0.4]}, pose: [0.625, 0.545]}
  - {shape: {box: [0.918, 0.100, 0.4]}, pose: [1.757, 0.545]}
  - {shape: {box: [0.420, 0.100, 0.4]}, pose: [2.798, 0.545]}
  - {shape: {box: [1.410, 0.100, 0.4]}, pose: [4.046, 0.545]}
  - {shape: {box: [0.308, 0.100, 0.4]}, pose: [5.277, 0.545]}
