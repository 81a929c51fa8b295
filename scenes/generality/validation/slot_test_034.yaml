# slot_test_034: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000034: agent_radius=0.170 shape=stick aspect=4 object=0.470x0.118 walls=3 clearance=0.030 gap=0.400 slot=0.178 wall_thickness=0.170
name: slot_test_034
bounds: [-3.560, -0.995, 3.560, 0.995]
robot: robots/disc_agent_r170.urdf
agent_start: [-2.660, -0.353]
object:
  shape: {box: [0.470, 0.118, 0.200]}
  start: [-2.602, -0.678]
goal: {center: [3.172, -0.078], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.170, 0.541, 0.4]}, pose: [-1.795, -0.725]}
  - {shape: {box: [0.170, 0.631, 0.4]}, pose: [-1.795, 0.039]}
  - {shape: {box: [0.170, 0.745, 0.4]}, pose: [0.025, -0.623]}
  - {shape: {box: [0.170, 0.427, 0.4]}, pose: [0.025, 0.141]}
  - {shape: {box: [0.170, 0.325, 0.4]}, pose: [1.865, -0.833]}
  - {shape: {box: [0.170, 0.847, 0.4]}, pose: [1.865, -0.069]}
  - {shape: {box: [0.756, 0.100, 0.4]}, pose: [-3.182, 0.305]}
  - {shape: {box: [0.524, 0.100, 0.4]}, pose: [-2.142, 0.305]}
  - {shape: {box: [1.100, 0.100, 0.4]}, pose: [-1.160, 0.305]}
  - {shape: {box: [0.150, 0.100, 0.4]}, pose: [-0.135, 0.305]}
  - {shape: {box: [0.556, 0.100, 0.4]}, pose: [0.388, 0.305]}
  - {shape: {box: [0.714, 0.100, 0.4]}, pose: [1.423, 0.305]}
  - {shape: {box: [0.800, 0.100, 0.4]}, pose: [2.350, 0.305]}
  - {shape: {box: [0.410, 0.100, 0.4]}, pose: [3.355, 0.305]}
