# yawed-slot_dev_029: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -0.972 rad is 1.038 rad from the start yaw -2.010 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 52: agent_radius=0.240 shape=stick aspect=4 object=0.854x0.214 walls=3 clearance=0.021 gap=0.522 slot=0.274 wall_thickness=0.554 yaw=-2.010 goal_yaw=-0.972 yaw_tolerance=0.200
name: yawed-slot_dev_029_2dof
bounds: [-5.591, -1.395, 5.591, 1.395]
robot: robots/disc_agent_r240.urdf
agent_start: [-4.216, -0.964]
object:
  shape: {box: [0.854, 0.214, 0.200]}
  start: [-3.572, -0.474, -2.010]
goal: {center: [4.910, -0.377], size: [0.300, 0.300], yaw: -0.972, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.554, 0.208, 0.4]}, pose: [-2.734, -1.291]}
  - {shape: {box: [0.554, 1.428, 0.4]}, pose: [-2.734, -0.199]}
  - {shape: {box: [0.554, 1.297, 0.4]}, pose: [0.000, -0.747]}
  - {shape: {box: [0.554, 0.339, 0.4]}, pose: [0.000, 0.345]}
  - {shape: {box: [0.554, 0.810, 0.4]}, pose: [2.814, -0.990]}
  - {shape: {box: [0.554, 0.826, 0.4]}, pose: [2.814, 0.102]}
  - {shape: {box: [0.765, 0.100, 0.4]}, pose: [-5.208, 0.465]}
  - {shape: {box: [1.293, 0.100, 0.4]}, pose: [-3.658, 0.465]}
  - {shape: {box: [0.734, 0.100, 0.4]}, pose: [-2.090, 0.465]}
  - {shape: {box: [0.924, 0.100, 0.4]}, pose: [-0.739, 0.465]}
  - {shape: {box: [0.550, 0.100, 0.4]}, pose: [0.552, 0.465]}
  - {shape: {box: [1.188, 0.100, 0.4]}, pose: [1.943, 0.465]}
  - {shape: {box: [1.193, 0.100, 0.4]}, pose: [3.688, 0.465]}
  - {shape: {box: [0.785, 0.100, 0.4]}, pose: [5.199, 0.465]}
