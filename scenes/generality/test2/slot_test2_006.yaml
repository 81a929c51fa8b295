# slot_test2_006: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000006: agent_radius=0.160 shape=stick aspect=4 object=0.471x0.118 walls=1 clearance=0.020 gap=0.360 slot=0.178 wall_thickness=0.171
name: slot_test2_006
bounds: [-1.756, -1.130, 1.756, 1.130]
robot: robots/disc_agent_r160.urdf
agent_start: [-0.487, -0.763]
object:
  shape: {box: [0.471, 0.118, 0.200]}
  start: [-1.149, -0.916]
goal: {center: [0.348, -0.794], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.171, 0.466, 0.4]}, pose: [-0.120, -0.897]}
  - {shape: {box: [0.171, 0.896, 0.4]}, pose: [-0.120, -0.038]}
  - {shape: {box: [0.450, 0.100, 0.4]}, pose: [-1.530, 0.360]}
  - {shape: {box: [0.740, 0.100, 0.4]}, pose: [-0.575, 0.360]}
  - {shape: {box: [0.428, 0.100, 0.4]}, pose: [0.179, 0.360]}
  - {shape: {box: [1.002, 0.100, 0.4]}, pose: [1.254, 0.360]}
