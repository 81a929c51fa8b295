# slot_test2_001: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000001: agent_radius=0.150 shape=stick aspect=3 object=0.463x0.154 walls=1 clearance=0.046 gap=0.392 slot=0.214 wall_thickness=0.163
name: slot_test2_001
bounds: [-1.602, -1.050, 1.602, 1.050]
robot: robots/disc_agent_r150.urdf
agent_start: [-0.608, 0.012]
object:
  shape: {box: [0.463, 0.154, 0.200]}
  start: [-0.985, -0.876]
goal: {center: [0.656, -0.177], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.163, 0.575, 0.4]}, pose: [-0.020, -0.762]}
  - {shape: {box: [0.163, 0.751, 0.4]}, pose: [-0.020, 0.115]}
  - {shape: {box: [0.795, 0.100, 0.4]}, pose: [-1.204, 0.440]}
  - {shape: {box: [0.313, 0.100, 0.4]}, pose: [-0.258, 0.440]}
  - {shape: {box: [0.208, 0.100, 0.4]}, pose: [0.165, 0.440]}
  - {shape: {box: [0.940, 0.100, 0.4]}, pose: [1.131, 0.440]}
