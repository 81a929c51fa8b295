# yawed-slot_test3_002: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.473 rad is 3.061 rad from the start yaw -1.749 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000003: agent_radius=0.220 shape=stick aspect=3 object=0.698x0.233 walls=1 clearance=0.026 gap=0.492 slot=0.293 wall_thickness=0.398 yaw=-1.749 goal_yaw=1.473 yaw_tolerance=0.200
name: yawed-slot_test3_002_2dof
bounds: [-2.309, -1.315, 2.309, 1.315]
robot: robots/disc_agent_r220.urdf
agent_start: [-1.212, -0.938]
object:
  shape: {box: [0.698, 0.233, 0.200]}
  start: [-1.037, -0.344, -1.749]
goal: {center: [1.261, -0.689], size: [0.300, 0.300], yaw: 1.473, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.398, 0.611, 0.4]}, pose: [-0.180, -1.010]}
  - {shape: {box: [0.398, 0.957, 0.4]}, pose: [-0.180, 0.067]}
  - {shape: {box: [1.064, 0.100, 0.4]}, pose: [-1.777, 0.495]}
  - {shape: {box: [0.374, 0.100, 0.4]}, pose: [-0.566, 0.495]}
  - {shape: {box: [1.592, 0.100, 0.4]}, pose: [0.815, 0.495]}
  - {shape: {box: [0.206, 0.100, 0.4]}, pose: [2.206, 0.495]}
