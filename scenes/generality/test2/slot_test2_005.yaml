# slot_test2_005: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000005: agent_radius=0.200 shape=stick aspect=4 object=1.023x0.256 walls=3 clearance=0.035 gap=0.470 slot=0.316 wall_thickness=0.723
name: slot_test2_005
bounds: [-5.735, -1.215, 5.735, 1.215]
robot: robots/disc_agent_r200.urdf
agent_start: [-5.130, -0.453]
object:
  shape: {box: [1.023, 0.256, 0.200]}
  start: [-4.376, -0.061]
goal: {center: [4.172, -0.474], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.723, 1.091, 0.4]}, pose: [-3.013, -0.669]}
  - {shape: {box: [0.723, 0.243, 0.4]}, pose: [-3.013, 0.314]}
  - {shape: {box: [0.723, 0.435, 0.4]}, pose: [0.280, -0.998]}
  - {shape: {box: [0.723, 0.899, 0.4]}, pose: [0.280, -0.014]}
  - {shape: {box: [0.723, 0.307, 0.4]}, pose: [3.233, -1.062]}
  - {shape: {box: [0.723, 1.027, 0.4]}, pose: [3.233, -0.079]}
  - {shape: {box: [1.046, 0.100, 0.4]}, pose: [-5.212, 0.385]}
  - {shape: {box: [0.844, 0.100, 0.4]}, pose: [-3.797, 0.385]}
  - {shape: {box: [0.469, 0.100, 0.4]}, pose: [-2.417, 0.385]}
  - {shape: {box: [1.631, 0.100, 0.4]}, pose: [-0.897, 0.385]}
  - {shape: {box: [0.865, 0.100, 0.4]}, pose: [1.074, 0.385]}
  - {shape: {box: [0.895, 0.100, 0.4]}, pose: [2.424, 0.385]}
  - {shape: {box: [1.422, 0.100, 0.4]}, pose: [4.305, 0.385]}
  - {shape: {box: [0.248, 0.100, 0.4]}, pose: [5.611, 0.385]}
