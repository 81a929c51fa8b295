# slot_test_024: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000024: agent_radius=0.250 shape=stick aspect=4 object=1.020x0.255 walls=1 clearance=0.042 gap=0.584 slot=0.315 wall_thickness=0.720
name: slot_test_024
bounds: [-2.980, -1.395, 2.980, 1.395]
robot: robots/disc_agent_r250.urdf
agent_start: [-2.466, -1.036]
object:
  shape: {box: [1.020, 0.255, 0.200]}
  start: [-1.550, -0.054]
goal: {center: [1.684, -0.820], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.720, 0.208, 0.4]}, pose: [-0.130, -1.291]}
  - {shape: {box: [0.720, 1.317, 0.4]}, pose: [-0.130, -0.213]}
  - {shape: {box: [0.895, 0.100, 0.4]}, pose: [-2.532, 0.395]}
  - {shape: {box: [1.011, 0.100, 0.4]}, pose: [-0.995, 0.395]}
  - {shape: {box: [0.822, 0.100, 0.4]}, pose: [0.641, 0.395]}
  - {shape: {box: [1.344, 0.100, 0.4]}, pose: [2.308, 0.395]}
