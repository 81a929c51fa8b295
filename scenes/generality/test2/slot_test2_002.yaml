# slot_test2_002: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000002: agent_radius=0.210 shape=stick aspect=4 object=1.002x0.251 walls=4 clearance=0.035 gap=0.490 slot=0.311 wall_thickness=0.702
name: slot_test2_002
bounds: [-7.204, -1.270, 7.204, 1.270]
robot: robots/disc_agent_r210.urdf
agent_start: [-6.922, -0.626]
object:
  shape: {box: [1.002, 0.251, 0.200]}
  start: [-5.581, -0.822]
goal: {center: [6.198, -0.109], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.702, 0.595, 0.4]}, pose: [-4.583, -0.973]}
  - {shape: {box: [0.702, 0.885, 0.4]}, pose: [-4.583, 0.078]}
  - {shape: {box: [0.702, 0.663, 0.4]}, pose: [-1.301, -0.938]}
  - {shape: {box: [0.702, 0.816, 0.4]}, pose: [-1.301, 0.112]}
  - {shape: {box: [0.702, 1.042, 0.4]}, pose: [1.551, -0.749]}
  - {shape: {box: [0.702, 0.438, 0.4]}, pose: [1.551, 0.301]}
  - {shape: {box: [0.702, 0.324, 0.4]}, pose: [4.613, -1.108]}
  - {shape: {box: [0.702, 1.155, 0.4]}, pose: [4.613, -0.058]}
  - {shape: {box: [1.169, 0.100, 0.4]}, pose: [-6.619, 0.470]}
  - {shape: {box: [0.611, 0.100, 0.4]}, pose: [-5.239, 0.470]}
  - {shape: {box: [0.752, 0.100, 0.4]}, pose: [-3.856, 0.470]}
  - {shape: {box: [1.338, 0.100, 0.4]}, pose: [-2.321, 0.470]}
  - {shape: {box: [0.216, 0.100, 0.4]}, pose: [-0.842, 0.470]}
  - {shape: {box: [1.444, 0.100, 0.4]}, pose: [0.478, 0.470]}
  - {shape: {box: [1.642, 0.100, 0.4]}, pose: [2.723, 0.470]}
  - {shape: {box: [0.228, 0.100, 0.4]}, pose: [4.148, 0.470]}
  - {shape: {box: [1.383, 0.100, 0.4]}, pose: [5.656, 0.470]}
  - {shape: {box: [0.367, 0.100, 0.4]}, pose: [7.020, 0.470]}
