# slot_test2_040: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000040: agent_radius=0.240 shape=stick aspect=3 object=0.737x0.246 walls=1 clearance=0.013 gap=0.506 slot=0.306 wall_thickness=0.437
name: slot_test2_040
bounds: [-2.643, -1.400, 2.643, 1.400]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.080, -0.222]
object:
  shape: {box: [0.737, 0.246, 0.200]}
  start: [-0.889, -0.864]
goal: {center: [2.195, -0.914], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.437, 0.912, 0.4]}, pose: [-0.025, -0.944]}
  - {shape: {box: [0.437, 0.622, 0.4]}, pose: [-0.025, 0.129]}
  - {shape: {box: [0.735, 0.100, 0.4]}, pose: [-2.276, 0.390]}
  - {shape: {box: [1.159, 0.100, 0.4]}, pose: [-0.823, 0.390]}
  - {shape: {box: [1.286, 0.100, 0.4]}, pose: [0.837, 0.390]}
  - {shape: {box: [0.658, 0.100, 0.4]}, pose: [2.315, 0.390]}
