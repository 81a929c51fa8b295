# yawed-slot_test2_018: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.969 rad is 1.907 rad from the start yaw 2.876 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000033: agent_radius=0.110 shape=stick aspect=5 object=0.459x0.092 walls=1 clearance=0.024 gap=0.268 slot=0.152 wall_thickness=0.159 yaw=2.876 goal_yaw=0.969 yaw_tolerance=0.200
name: yawed-slot_test2_018_2dof
bounds: [-1.610, -1.050, 1.610, 1.050]
robot: robots/disc_agent_r110.urdf
agent_start: [-1.038, -0.681]
object:
  shape: {box: [0.459, 0.092, 0.200]}
  start: [-0.919, -0.169, 2.876]
goal: {center: [0.561, -0.284], size: [0.300, 0.300], yaw: 0.969, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.159, 0.623, 0.4]}, pose: [-0.160, -0.739]}
  - {shape: {box: [0.159, 0.645, 0.4]}, pose: [-0.160, 0.048]}
  - {shape: {box: [0.251, 0.100, 0.4]}, pose: [-1.484, 0.320]}
  - {shape: {box: [0.851, 0.100, 0.4]}, pose: [-0.665, 0.320]}
  - {shape: {box: [1.181, 0.100, 0.4]}, pose: [0.510, 0.320]}
  - {shape: {box: [0.241, 0.100, 0.4]}, pose: [1.489, 0.320]}
