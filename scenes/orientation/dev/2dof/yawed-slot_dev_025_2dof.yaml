# yawed-slot_dev_025: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.233 rad is 3.040 rad from the start yaw 1.010 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 47: agent_radius=0.210 shape=stick aspect=2 object=0.622x0.311 walls=4 clearance=0.041 gap=0.502 slot=0.371 wall_thickness=0.322 yaw=1.010 goal_yaw=-2.233 yaw_tolerance=0.200
name: yawed-slot_dev_025_2dof
bounds: [-5.919, -1.200, 5.919, 1.200]
robot: robots/disc_agent_r210.urdf
agent_start: [-4.075, -0.125]
object:
  shape: {box: [0.622, 0.311, 0.200]}
  start: [-4.301, -0.788, 1.010]
goal: {center: [4.267, -0.579], size: [0.300, 0.300], yaw: -2.233, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.322, 0.665, 0.4]}, pose: [-3.528, -0.867]}
  - {shape: {box: [0.322, 0.664, 0.4]}, pose: [-3.528, 0.168]}
  - {shape: {box: [0.322, 0.460, 0.4]}, pose: [-1.176, -0.970]}
  - {shape: {box: [0.322, 0.870, 0.4]}, pose: [-1.176, 0.065]}
  - {shape: {box: [0.322, 0.476, 0.4]}, pose: [1.076, -0.962]}
  - {shape: {box: [0.322, 0.854, 0.4]}, pose: [1.076, 0.073]}
  - {shape: {box: [0.322, 1.077, 0.4]}, pose: [3.618, -0.662]}
  - {shape: {box: [0.322, 0.253, 0.4]}, pose: [3.618, 0.374]}
  - {shape: {box: [1.671, 0.100, 0.4]}, pose: [-5.083, 0.450]}
  - {shape: {box: [0.057, 0.100, 0.4]}, pose: [-3.717, 0.450]}
  - {shape: {box: [0.735, 0.100, 0.4]}, pose: [-2.999, 0.450]}
  - {shape: {box: [0.793, 0.100, 0.4]}, pose: [-1.734, 0.450]}
  - {shape: {box: [1.190, 0.100, 0.4]}, pose: [-0.420, 0.450]}
  - {shape: {box: [0.238, 0.100, 0.4]}, pose: [0.796, 0.450]}
  - {shape: {box: [0.834, 0.100, 0.4]}, pose: [1.654, 0.450]}
  - {shape: {box: [0.884, 0.100, 0.4]}, pose: [3.015, 0.450]}
  - {shape: {box: [0.164, 0.100, 0.4]}, pose: [3.861, 0.450]}
  - {shape: {box: [1.474, 0.100, 0.4]}, pose: [5.182, 0.450]}
