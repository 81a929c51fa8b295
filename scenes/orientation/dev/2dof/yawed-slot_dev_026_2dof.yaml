# yawed-slot_dev_026: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.524 rad is 1.014 rad from the start yaw -0.510 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 48: agent_radius=0.170 shape=stick aspect=2 object=0.480x0.240 walls=1 clearance=0.043 gap=0.426 slot=0.300 wall_thickness=0.180 yaw=-0.510 goal_yaw=-1.524 yaw_tolerance=0.200
name: yawed-slot_dev_026_2dof
bounds: [-1.850, -1.065, 1.850, 1.065]
robot: robots/disc_agent_r170.urdf
agent_start: [-0.648, -0.264]
object:
  shape: {box: [0.480, 0.240, 0.200]}
  start: [-1.125, -0.060, -0.510]
goal: {center: [0.777, -0.426], size: [0.300, 0.300], yaw: -1.524, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.180, 0.157, 0.4]}, pose: [-0.100, -0.986]}
  - {shape: {box: [0.180, 0.973, 0.4]}, pose: [-0.100, -0.121]}
  - {shape: {box: [0.535, 0.100, 0.4]}, pose: [-1.583, 0.315]}
  - {shape: {box: [0.699, 0.100, 0.4]}, pose: [-0.540, 0.315]}
  - {shape: {box: [0.762, 0.100, 0.4]}, pose: [0.371, 0.315]}
  - {shape: {box: [0.672, 0.100, 0.4]}, pose: [1.514, 0.315]}
