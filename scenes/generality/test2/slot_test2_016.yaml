# slot_test2_016: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000016: agent_radius=0.140 shape=stick aspect=3 object=0.419x0.140 walls=1 clearance=0.028 gap=0.336 slot=0.200 wall_thickness=0.119
name: slot_test2_016
bounds: [-1.425, -0.940, 1.425, 0.940]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.192, 0.123]
object:
  shape: {box: [0.419, 0.140, 0.200]}
  start: [-0.678, -0.660]
goal: {center: [0.925, -0.464], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.119, 0.147, 0.4]}, pose: [-0.015, -0.867]}
  - {shape: {box: [0.119, 1.023, 0.4]}, pose: [-0.015, -0.082]}
  - {shape: {box: [0.436, 0.100, 0.4]}, pose: [-1.207, 0.380]}
  - {shape: {box: [0.578, 0.100, 0.4]}, pose: [-0.364, 0.380]}
  - {shape: {box: [0.658, 0.100, 0.4]}, pose: [0.373, 0.380]}
  - {shape: {box: [0.386, 0.100, 0.4]}, pose: [1.231, 0.380]}
