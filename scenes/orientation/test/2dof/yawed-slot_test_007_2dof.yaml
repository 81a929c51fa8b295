# yawed-slot_test_007: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.570 rad is 0.351 rad from the start yaw 1.921 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000022: agent_radius=0.120 shape=stick aspect=3 object=0.391x0.130 walls=1 clearance=0.026 gap=0.292 slot=0.190 wall_thickness=0.091 yaw=1.921 goal_yaw=1.570 yaw_tolerance=0.200
name: yawed-slot_test_007_2dof
bounds: [-1.280, -1.145, 1.280, 1.145]
robot: robots/disc_agent_r120.urdf
agent_start: [-0.356, -0.039]
object:
  shape: {box: [0.391, 0.130, 0.200]}
  start: [-0.560, -0.358, 1.921]
goal: {center: [0.419, -0.798], size: [0.300, 0.300], yaw: 1.570, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.091, 0.484, 0.4]}, pose: [0.015, -0.903]}
  - {shape: {box: [0.091, 0.886, 0.4]}, pose: [0.015, -0.028]}
  - {shape: {box: [0.153, 0.100, 0.4]}, pose: [-1.204, 0.365]}
  - {shape: {box: [0.805, 0.100, 0.4]}, pose: [-0.433, 0.365]}
  - {shape: {box: [0.263, 0.100, 0.4]}, pose: [0.192, 0.365]}
  - {shape: {box: [0.665, 0.100, 0.4]}, pose: [0.948, 0.365]}
