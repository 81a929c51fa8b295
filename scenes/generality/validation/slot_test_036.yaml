# slot_test_036: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000036: agent_radius=0.120 shape=stick aspect=5 object=0.419x0.084 walls=1 clearance=0.015 gap=0.270 slot=0.144 wall_thickness=0.119
name: slot_test_036
bounds: [-1.450, -0.925, 1.450, 0.925]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.040, -0.265]
object:
  shape: {box: [0.419, 0.084, 0.200]}
  start: [-0.818, 0.174]
goal: {center: [1.002, -0.509], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.119, 0.565, 0.4]}, pose: [0.050, -0.643]}
  - {shape: {box: [0.119, 0.671, 0.4]}, pose: [0.050, 0.120]}
  - {shape: {box: [0.068, 0.100, 0.4]}, pose: [-1.415, 0.405]}
  - {shape: {box: [1.102, 0.100, 0.4]}, pose: [-0.560, 0.405]}
  - {shape: {box: [0.372, 0.100, 0.4]}, pose: [0.296, 0.405]}
  - {shape: {box: [0.698, 0.100, 0.4]}, pose: [1.100, 0.405]}
