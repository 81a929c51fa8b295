# slot_test_042: generality test problem of `regrasp scenes --family slot --set test`.
# slot seed 1000042: agent_radius=0.180 shape=stick aspect=2 object=0.510x0.255 walls=4 clearance=0.042 gap=0.444 slot=0.315 wall_thickness=0.210
name: slot_test_042
bounds: [-4.595, -1.370, 4.595, 1.370]
robot: robots/disc_agent_r180.urdf
agent_start: [-4.314, -0.227]
object:
  shape: {box: [0.510, 0.255, 0.200]}
  start: [-3.767, -0.838]
goal: {center: [3.324, -1.126], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.210, 1.183, 0.4]}, pose: [-2.910, -0.778]}
  - {shape: {box: [0.210, 0.462, 0.4]}, pose: [-2.910, 0.359]}
  - {shape: {box: [0.210, 1.183, 0.4]}, pose: [-0.810, -0.779]}
  - {shape: {box: [0.210, 0.463, 0.4]}, pose: [-0.810, 0.359]}
  - {shape: {box: [0.210, 1.191, 0.4]}, pose: [1.030, -0.775]}
  - {shape: {box: [0.210, 0.455, 0.4]}, pose: [1.030, 0.363]}
  - {shape: {box: [0.210, 0.641, 0.4]}, pose: [2.820, -1.050]}
  - {shape: {box: [0.210, 1.005, 0.4]}, pose: [2.820, 0.088]}
  - {shape: {box: [0.906, 0.100, 0.4]}, pose: [-4.142, 0.540]}
  - {shape: {box: [0.230, 0.100, 0.4]}, pose: [-3.130, 0.540]}
  - {shape: {box: [0.160, 0.100, 0.4]}, pose: [-2.725, 0.540]}
  - {shape: {box: [1.286, 0.100, 0.4]}, pose: [-1.558, 0.540]}
  - {shape: {box: [0.981, 0.100, 0.4]}, pose: [-0.215, 0.540]}
  - {shape: {box: [0.205, 0.100, 0.4]}, pose: [0.823, 0.540]}
  - {shape: {box: [0.381, 0.100, 0.4]}, pose: [1.325, 0.540]}
  - {shape: {box: [0.755, 0.100, 0.4]}, pose: [2.337, 0.540]}
  - {shape: {box: [0.119, 0.100, 0.4]}, pose: [2.984, 0.540]}
  - {shape: {box: [1.107, 0.100, 0.4]}, pose: [4.042, 0.540]}
