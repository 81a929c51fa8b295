# yawed-slot_dev_002: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.471 rad is 0.776 rad from the start yaw 0.695 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2: agent_radius=0.190 shape=stick aspect=2 object=0.526x0.263 walls=3 clearance=0.036 gap=0.452 slot=0.323 wall_thickness=0.226 yaw=0.695 goal_yaw=1.471 yaw_tolerance=0.200
name: yawed-slot_dev_002_2dof
bounds: [-4.124, -1.400, 4.124, 1.400]
robot: robots/disc_agent_r190.urdf
agent_start: [-2.428, -0.837]
object:
  shape: {box: [0.526, 0.263, 0.200]}
  start: [-2.936, 0.015, 0.695]
goal: {center: [3.656, -0.040], size: [0.300, 0.300], yaw: 1.471, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.226, 0.859, 0.4]}, pose: [-1.981, -0.971]}
  - {shape: {box: [0.226, 0.749, 0.4]}, pose: [-1.981, 0.156]}
  - {shape: {box: [0.226, 0.703, 0.4]}, pose: [0.185, -1.049]}
  - {shape: {box: [0.226, 0.905, 0.4]}, pose: [0.185, 0.078]}
  - {shape: {box: [0.226, 1.218, 0.4]}, pose: [2.091, -0.791]}
  - {shape: {box: [0.226, 0.389, 0.4]}, pose: [2.091, 0.336]}
  - {shape: {box: [0.942, 0.100, 0.4]}, pose: [-3.653, 0.480]}
  - {shape: {box: [0.636, 0.100, 0.4]}, pose: [-2.412, 0.480]}
  - {shape: {box: [0.385, 0.100, 0.4]}, pose: [-1.675, 0.480]}
  - {shape: {box: [1.103, 0.100, 0.4]}, pose: [-0.479, 0.480]}
  - {shape: {box: [0.630, 0.100, 0.4]}, pose: [0.613, 0.480]}
  - {shape: {box: [0.598, 0.100, 0.4]}, pose: [1.679, 0.480]}
  - {shape: {box: [1.041, 0.100, 0.4]}, pose: [2.724, 0.480]}
  - {shape: {box: [0.427, 0.100, 0.4]}, pose: [3.910, 0.480]}
