# slot_test_031: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000031: agent_radius=0.150 shape=stick aspect=2 object=0.398x0.199 walls=1 clearance=0.018 gap=0.336 slot=0.259 wall_thickness=0.098
name: slot_test_031
bounds: [-1.644, -1.160, 1.644, 1.160]
robot: robots/disc_agent_r150.urdf
agent_start: [-1.064, -0.217]
object:
  shape: {box: [0.398, 0.199, 0.200]}
  start: [-0.882, -0.579]
goal: {center: [1.082, -0.384], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.098, 0.698, 0.4]}, pose: [-0.135, -0.811]}
  - {shape: {box: [0.098, 0.802, 0.4]}, pose: [-0.135, 0.199]}
  - {shape: {box: [0.767, 0.100, 0.4]}, pose: [-1.261, 0.550]}
  - {shape: {box: [0.357, 0.100, 0.4]}, pose: [-0.363, 0.550]}
  - {shape: {box: [0.494, 0.100, 0.4]}, pose: [0.161, 0.550]}
  - {shape: {box: [0.900, 0.100, 0.4]}, pose: [1.194, 0.550]}
