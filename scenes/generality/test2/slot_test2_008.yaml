# slot_test2_008: generality test2 problem of `regrasp scenes --family slot --set test2`.
# slot seed 2000008: agent_radius=0.120 shape=stick aspect=4 object=0.459x0.115 walls=4 clearance=0.022 gap=0.284 slot=0.175 wall_thickness=0.159
name: slot_test2_008
bounds: [-4.343, -0.930, 4.343, 0.930]
robot: robots/disc_agent_r120.urdf
agent_start: [-3.739, -0.427]
object:
  shape: {box: [0.459, 0.115, 0.200]}
  start: [-3.486, -0.210]
goal: {center: [3.791, -0.420], size: [0.300, 0.300]}
obstacles:
  - {shape: {box: [0.159, 0.308, 0.4]}, pose: [-2.653, -0.776]}
  - {shape: {box: [0.159, 0.697, 0.4]}, pose: [-2.653, -0.098]}
  - {shape: {box: [0.159, 0.195, 0.4]}, pose: [-0.874, -0.832]}
  - {shape: {box: [0.159, 0.810, 0.4]}, pose: [-0.874, -0.155]}
  - {shape: {box: [0.159, 0.480, 0.4]}, pose: [0.724, -0.690]}
  - {shape: {box: [0.159, 0.525, 0.4]}, pose: [0.724, -0.012]}
  - {shape: {box: [0.159, 0.739, 0.4]}, pose: [2.573, -0.560]}
  - {shape: {box: [0.159, 0.266, 0.4]}, pose: [2.573, 0.117]}
  - {shape: {box: [0.933, 0.100, 0.4]}, pose: [-3.877, 0.200]}
  - {shape: {box: [0.393, 0.100, 0.4]}, pose: [-2.929, 0.200]}
  - {shape: {box: [0.692, 0.100, 0.4]}, pose: [-2.228, 0.200]}
  - {shape: {box: [0.644, 0.100, 0.4]}, pose: [-1.276, 0.200]}
  - {shape: {box: [0.234, 0.100, 0.4]}, pose: [-0.678, 0.200]}
  - {shape: {box: [0.922, 0.100, 0.4]}, pose: [0.184, 0.200]}
  - {shape: {box: [1.233, 0.100, 0.4]}, pose: [1.420, 0.200]}
  - {shape: {box: [0.173, 0.100, 0.4]}, pose: [2.407, 0.200]}
  - {shape: {box: [0.275, 0.100, 0.4]}, pose: [2.790, 0.200]}
  - {shape: {box: [1.131, 0.100, 0.4]}, pose: [3.777, 0.200]}
