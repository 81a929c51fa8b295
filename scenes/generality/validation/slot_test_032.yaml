# slot_test_032: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000032: agent_radius=0.190 shape=stick aspect=5 object=1.045x0.209 walls=2 clearance=0.024 gap=0.428 slot=0.269 wall_thickness=0.745
name: slot_test_032
bounds: [-4.370, -1.275, 4.370, 1.275]
robot: robots/disc_agent_r190.urdf
agent_start: [-3.245, 0.090]
object:
  shape: {box: [1.045, 0.209, 0.200]}
  start: [-2.980, -0.407]
goal: {center: [2.906, 0.288], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.745, 0.161, 0.4]}, pose: [-1.547, -1.194]}
  - {shape: {box: [0.745, 1.490, 0.4]}, pose: [-1.547, -0.100]}
  - {shape: {box: [0.745, 1.390, 0.4]}, pose: [1.728, -0.580]}
  - {shape: {box: [0.745, 0.261, 0.4]}, pose: [1.728, 0.515]}
  - {shape: {box: [1.700, 0.100, 0.4]}, pose: [-3.520, 0.595]}
  - {shape: {box: [0.322, 0.100, 0.4]}, pose: [-2.081, 0.595]}
  - {shape: {box: [1.832, 0.100, 0.4]}, pose: [-0.259, 0.595]}
  - {shape: {box: [0.270, 0.100, 0.4]}, pose: [1.220, 0.595]}
  - {shape: {box: [0.900, 0.100, 0.4]}, pose: [2.550, 0.595]}
  - {shape: {box: [0.942, 0.100, 0.4]}, pose: [3.899, 0.595]}
