# yawed-slot_test_015: orientation test problem of `regrasp scenes --family yawed-slot --set test` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.784 rad is 2.639 rad from the start yaw 0.145 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 1000031: agent_radius=0.150 shape=stick aspect=2 object=0.398x0.199 walls=3 clearance=0.018 gap=0.336 slot=0.259 wall_thickness=0.098 yaw=0.145 goal_yaw=2.784 yaw_tolerance=0.200
name: yawed-slot_test_015_2dof
bounds: [-3.217, -1.275, 3.217, 1.275]
robot: robots/disc_agent_r150.urdf
agent_start: [-2.039, -0.096]
object:
  shape: {box: [0.398, 0.199, 0.200]}
  start: [-2.316, -0.944, 0.145]
goal: {center: [1.979, -1.071], size: [0.300, 0.300], yaw: 2.784, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.098, 0.975, 0.4]}, pose: [-1.768, -0.788]}
  - {shape: {box: [0.098, 0.587, 0.4]}, pose: [-1.768, 0.252]}
  - {shape: {box: [0.098, 0.538, 0.4]}, pose: [-0.210, -1.006]}
  - {shape: {box: [0.098, 1.022, 0.4]}, pose: [-0.210, 0.034]}
  - {shape: {box: [0.098, 0.514, 0.4]}, pose: [1.618, -1.018]}
  - {shape: {box: [0.098, 1.048, 0.4]}, pose: [1.618, 0.021]}
  - {shape: {box: [0.356, 0.100, 0.4]}, pose: [-3.039, 0.495]}
  - {shape: {box: [0.708, 0.100, 0.4]}, pose: [-2.171, 0.495]}
  - {shape: {box: [0.813, 0.100, 0.4]}, pose: [-1.312, 0.495]}
  - {shape: {box: [0.311, 0.100, 0.4]}, pose: [-0.414, 0.495]}
  - {shape: {box: [0.641, 0.100, 0.4]}, pose: [0.160, 0.495]}
  - {shape: {box: [0.753, 0.100, 0.4]}, pose: [1.192, 0.495]}
  - {shape: {box: [0.458, 0.100, 0.4]}, pose: [1.896, 0.495]}
  - {shape: {box: [0.756, 0.100, 0.4]}, pose: [2.839, 0.495]}
