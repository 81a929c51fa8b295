# slot_test2_022: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000022: agent_radius=0.220 shape=stick aspect=3 object=0.720x0.240 walls=1 clearance=0.027 gap=0.494 slot=0.300 wall_thickness=0.420
name: slot_test2_022
bounds: [-2.235, -1.240, 2.235, 1.240]
robot: robots/disc_agent_r220.urdf
agent_start: [-0.977, -0.296]
object:
  shape: {box: [0.720, 0.240, 0.200]}
  start: [-1.001, -0.756]
goal: {center: [1.543, -0.547], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.420, 0.598, 0.4]}, pose: [-0.035, -0.941]}
  - {shape: {box: [0.420, 0.932, 0.4]}, pose: [-0.035, 0.124]}
  - {shape: {box: [0.803, 0.100, 0.4]}, pose: [-1.834, 0.540]}
  - {shape: {box: [0.693, 0.100, 0.4]}, pose: [-0.592, 0.540]}
  - {shape: {box: [0.993, 0.100, 0.4]}, pose: [0.671, 0.540]}
  - {shape: {box: [0.573, 0.100, 0.4]}, pose: [1.949, 0.540]}
