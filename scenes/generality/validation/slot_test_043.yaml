# slot_test_043: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000043: agent_radius=0.240 shape=stick aspect=4 object=1.069x0.267 walls=1 clearance=0.017 gap=0.514 slot=0.327 wall_thickness=0.769
name: slot_test_043
bounds: [-2.950, -1.275, 2.950, 1.275]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.212, 0.172]
object:
  shape: {box: [1.069, 0.267, 0.200]}
  start: [-1.526, -0.259]
goal: {center: [1.913, -0.613], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.769, 0.404, 0.4]}, pose: [-0.235, -1.073]}
  - {shape: {box: [0.769, 1.109, 0.4]}, pose: [-0.235, 0.011]}
  - {shape: {box: [0.580, 0.100, 0.4]}, pose: [-2.659, 0.515]}
  - {shape: {box: [1.236, 0.100, 0.4]}, pose: [-1.238, 0.515]}
  - {shape: {box: [1.838, 0.100, 0.4]}, pose: [1.069, 0.515]}
  - {shape: {box: [0.448, 0.100, 0.4]}, pose: [2.726, 0.515]}
