# yawed-slot_test2_025: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -2.003 rad is 2.994 rad from the start yaw 1.286 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000043: agent_radius=0.120 shape=stick aspect=3 object=0.411x0.137 walls=2 clearance=0.035 gap=0.310 slot=0.197 wall_thickness=0.111 yaw=1.286 goal_yaw=-2.003 yaw_tolerance=0.200
name: yawed-slot_test2_025_2dof
bounds: [-2.181, -0.895, 2.181, 0.895]
robot: robots/disc_agent_r120.urdf
agent_start: [-1.500, -0.616]
object:
  shape: {box: [0.411, 0.137, 0.200]}
  start: [-1.420, -0.063, 1.286]
goal: {center: [1.877, -0.391], size: [0.300, 0.300], yaw: -2.003, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.111, 0.176, 0.4]}, pose: [-0.856, -0.807]}
  - {shape: {box: [0.111, 0.828, 0.4]}, pose: [-0.856, -0.109]}
  - {shape: {box: [0.111, 0.670, 0.4]}, pose: [0.565, -0.560]}
  - {shape: {box: [0.111, 0.333, 0.4]}, pose: [0.565, 0.139]}
  - {shape: {box: [0.762, 0.100, 0.4]}, pose: [-1.800, 0.255]}
  - {shape: {box: [0.198, 0.100, 0.4]}, pose: [-1.010, 0.255]}
  - {shape: {box: [0.349, 0.100, 0.4]}, pose: [-0.626, 0.255]}
  - {shape: {box: [0.651, 0.100, 0.4]}, pose: [0.184, 0.255]}
  - {shape: {box: [0.074, 0.100, 0.4]}, pose: [0.658, 0.255]}
  - {shape: {box: [1.176, 0.100, 0.4]}, pose: [1.593, 0.255]}
