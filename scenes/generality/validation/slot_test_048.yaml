# slot_test_048: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000048: agent_radius=0.250 shape=stick aspect=2 object=0.747x0.374 walls=3 clearance=0.035 gap=0.570 slot=0.434 wall_thickness=0.447
name: slot_test_048
bounds: [-5.120, -1.630, 5.120, 1.630]
robot: robots/disc_agent_r250.urdf
agent_start: [-3.731, -1.169]
object:
  shape: {box: [0.747, 0.374, 0.200]}
  start: [-3.577, -0.016]
goal: {center: [4.325, -0.686], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.447, 1.353, 0.4]}, pose: [-2.797, -0.954]}
  - {shape: {box: [0.447, 0.583, 0.4]}, pose: [-2.797, 0.448]}
  - {shape: {box: [0.447, 0.829, 0.4]}, pose: [-0.160, -1.216]}
  - {shape: {box: [0.447, 1.107, 0.4]}, pose: [-0.160, 0.186]}
  - {shape: {box: [0.447, 0.608, 0.4]}, pose: [2.607, -1.326]}
  - {shape: {box: [0.447, 1.328, 0.4]}, pose: [2.607, 0.076]}
  - {shape: {box: [0.662, 0.100, 0.4]}, pose: [-4.789, 0.690]}
  - {shape: {box: [0.868, 0.100, 0.4]}, pose: [-3.454, 0.690]}
  - {shape: {box: [1.533, 0.100, 0.4]}, pose: [-1.807, 0.690]}
  - {shape: {box: [0.087, 0.100, 0.4]}, pose: [-0.427, 0.690]}
  - {shape: {box: [0.078, 0.100, 0.4]}, pose: [0.103, 0.690]}
  - {shape: {box: [1.672, 0.100, 0.4]}, pose: [1.547, 0.690]}
  - {shape: {box: [1.018, 0.100, 0.4]}, pose: [3.339, 0.690]}
  - {shape: {box: [0.702, 0.100, 0.4]}, pose: [4.770, 0.690]}
