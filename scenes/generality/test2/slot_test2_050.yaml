# slot_test2_050: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000050: agent_radius=0.240 shape=stick aspect=5 object=0.564x0.113 walls=2 clearance=0.013 gap=0.506 slot=0.173 wall_thickness=0.264
name: slot_test2_050
bounds: [-3.344, -1.365, 3.344, 1.365]
robot: robots/disc_agent_r240.urdf
agent_start: [-2.456, -1.070]
object:
  shape: {box: [0.564, 0.113, 0.200]}
  start: [-1.833, -0.155]
goal: {center: [2.097, -0.045], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.264, 0.848, 0.4]}, pose: [-1.162, -0.941]}
  - {shape: {box: [0.264, 0.870, 0.4]}, pose: [-1.162, 0.090]}
  - {shape: {box: [0.264, 0.693, 0.4]}, pose: [1.252, -1.019]}
  - {shape: {box: [0.264, 1.025, 0.4]}, pose: [1.252, 0.013]}
  - {shape: {box: [1.278, 0.100, 0.4]}, pose: [-2.705, 0.475]}
  - {shape: {box: [0.266, 0.100, 0.4]}, pose: [-1.427, 0.475]}
  - {shape: {box: [1.149, 0.100, 0.4]}, pose: [-0.456, 0.475]}
  - {shape: {box: [0.495, 0.100, 0.4]}, pose: [0.873, 0.475]}
  - {shape: {box: [1.128, 0.100, 0.4]}, pose: [1.948, 0.475]}
  - {shape: {box: [0.326, 0.100, 0.4]}, pose: [3.181, 0.475]}
