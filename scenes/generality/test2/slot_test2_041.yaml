# slot_test2_041: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000041: agent_radius=0.180 shape=stick aspect=3 object=0.452x0.151 walls=1 clearance=0.019 gap=0.398 slot=0.211 wall_thickness=0.152
name: slot_test2_041
bounds: [-1.946, -1.300, 1.946, 1.300]
robot: robots/disc_agent_r180.urdf
agent_start: [-1.266, -0.118]
object:
  shape: {box: [0.452, 0.151, 0.200]}
  start: [-0.459, 0.006]
goal: {center: [1.049, -0.479], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.152, 1.038, 0.4]}, pose: [0.020, -0.781]}
  - {shape: {box: [0.152, 0.712, 0.4]}, pose: [0.020, 0.304]}
  - {shape: {box: [1.024, 0.100, 0.4]}, pose: [-1.434, 0.610]}
  - {shape: {box: [0.468, 0.100, 0.4]}, pose: [-0.290, 0.610]}
  - {shape: {box: [1.307, 0.100, 0.4]}, pose: [0.750, 0.610]}
  - {shape: {box: [0.145, 0.100, 0.4]}, pose: [1.874, 0.610]}
