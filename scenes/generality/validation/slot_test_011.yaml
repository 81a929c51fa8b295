# slot_test_011: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000011: agent_radius=0.240 shape=stick aspect=2 object=0.669x0.335 walls=1 clearance=0.035 gap=0.550 slot=0.395 wall_thickness=0.369
name: slot_test_011
bounds: [-2.440, -1.315, 2.440, 1.315]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.023, -0.559]
object:
  shape: {box: [0.669, 0.335, 0.200]}
  start: [-0.845, -0.992]
goal: {center: [1.799, -0.715], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.369, 0.709, 0.4]}, pose: [-0.055, -0.961]}
  - {shape: {box: [0.369, 0.727, 0.4]}, pose: [-0.055, 0.152]}
  - {shape: {box: [0.665, 0.100, 0.4]}, pose: [-2.107, 0.465]}
  - {shape: {box: [0.985, 0.100, 0.4]}, pose: [-0.732, 0.465]}
  - {shape: {box: [1.569, 0.100, 0.4]}, pose: [0.914, 0.465]}
  - {shape: {box: [0.191, 0.100, 0.4]}, pose: [2.344, 0.465]}
