# yawed-slot_dev_010: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.429 rad is 1.015 rad from the start yaw 0.414 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 19: agent_radius=0.210 shape=stick aspect=2 object=0.562x0.281 walls=4 clearance=0.034 gap=0.488 slot=0.341 wall_thickness=0.262 yaw=0.414 goal_yaw=1.429 yaw_tolerance=0.200
name: yawed-slot_dev_010_2dof
bounds: [-5.264, -1.460, 5.264, 1.460]
robot: robots/disc_agent_r210.urdf
agent_start: [-3.800, -0.811]
object:
  shape: {box: [0.562, 0.281, 0.200]}
  start: [-4.494, 0.146, 0.414]
goal: {center: [4.640, 0.162], size: [0.300, 0.300], yaw: 1.429, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.262, 1.347, 0.4]}, pose: [-3.123, -0.786]}
  - {shape: {box: [0.262, 0.501, 0.4]}, pose: [-3.123, 0.479]}
  - {shape: {box: [0.262, 1.475, 0.4]}, pose: [-0.981, -0.722]}
  - {shape: {box: [0.262, 0.373, 0.4]}, pose: [-0.981, 0.543]}
  - {shape: {box: [0.262, 1.499, 0.4]}, pose: [1.351, -0.710]}
  - {shape: {box: [0.262, 0.349, 0.4]}, pose: [1.351, 0.555]}
  - {shape: {box: [0.262, 1.527, 0.4]}, pose: [3.403, -0.696]}
  - {shape: {box: [0.262, 0.321, 0.4]}, pose: [3.403, 0.569]}
  - {shape: {box: [0.901, 0.100, 0.4]}, pose: [-4.814, 0.680]}
  - {shape: {box: [0.621, 0.100, 0.4]}, pose: [-3.565, 0.680]}
  - {shape: {box: [0.143, 0.100, 0.4]}, pose: [-2.921, 0.680]}
  - {shape: {box: [1.249, 0.100, 0.4]}, pose: [-1.737, 0.680]}
  - {shape: {box: [0.878, 0.100, 0.4]}, pose: [-0.411, 0.680]}
  - {shape: {box: [0.704, 0.100, 0.4]}, pose: [0.868, 0.680]}
  - {shape: {box: [0.822, 0.100, 0.4]}, pose: [1.893, 0.680]}
  - {shape: {box: [0.480, 0.100, 0.4]}, pose: [3.032, 0.680]}
  - {shape: {box: [0.912, 0.100, 0.4]}, pose: [3.990, 0.680]}
  - {shape: {box: [0.330, 0.100, 0.4]}, pose: [5.099, 0.680]}
