# slot_test2_013: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000013: agent_radius=0.250 shape=stick aspect=3 object=0.705x0.235 walls=2 clearance=0.021 gap=0.542 slot=0.295 wall_thickness=0.405
name: slot_test2_013
bounds: [-3.720, -1.530, 3.720, 1.530]
robot: robots/disc_agent_r250.urdf
agent_start: [-2.881, 0.228]
object:
  shape: {box: [0.705, 0.235, 0.200]}
  start: [-2.309, -0.406]
goal: {center: [2.548, -0.029], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.405, 0.810, 0.4]}, pose: [-1.428, -1.125]}
  - {shape: {box: [0.405, 1.115, 0.4]}, pose: [-1.428, 0.133]}
  - {shape: {box: [0.405, 1.264, 0.4]}, pose: [1.438, -0.898]}
  - {shape: {box: [0.405, 0.661, 0.4]}, pose: [1.438, 0.360]}
  - {shape: {box: [0.729, 0.100, 0.4]}, pose: [-3.356, 0.640]}
  - {shape: {box: [0.819, 0.100, 0.4]}, pose: [-2.040, 0.640]}
  - {shape: {box: [1.102, 0.100, 0.4]}, pose: [-0.674, 0.640]}
  - {shape: {box: [0.816, 0.100, 0.4]}, pose: [0.827, 0.640]}
  - {shape: {box: [0.568, 0.100, 0.4]}, pose: [1.924, 0.640]}
  - {shape: {box: [0.970, 0.100, 0.4]}, pose: [3.235, 0.640]}
