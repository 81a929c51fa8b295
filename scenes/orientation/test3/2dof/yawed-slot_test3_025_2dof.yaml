# yawed-slot_test3_025: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.492 rad is 3.077 rad from the start yaw -0.585 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000039: agent_radius=0.140 shape=stick aspect=3 object=0.431x0.144 walls=2 clearance=0.018 gap=0.316 slot=0.204 wall_thickness=0.131 yaw=-0.585 goal_yaw=2.492 yaw_tolerance=0.200
name: yawed-slot_test3_025_2dof
bounds: [-2.286, -1.005, 2.286, 1.005]
robot: robots/disc_agent_r140.urdf
agent_start: [-1.161, -0.132]
object:
  shape: {box: [0.431, 0.144, 0.200]}
  start: [-1.733, -0.451, -0.585]
goal: {center: [1.550, -0.590], size: [0.300, 0.300], yaw: 2.492, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.131, 0.175, 0.4]}, pose: [-0.631, -0.917]}
  - {shape: {box: [0.131, 1.131, 0.4]}, pose: [-0.631, -0.060]}
  - {shape: {box: [0.131, 0.861, 0.4]}, pose: [0.930, -0.574]}
  - {shape: {box: [0.131, 0.445, 0.4]}, pose: [0.930, 0.283]}
  - {shape: {box: [0.151, 0.100, 0.4]}, pose: [-2.211, 0.455]}
  - {shape: {box: [1.123, 0.100, 0.4]}, pose: [-1.258, 0.455]}
  - {shape: {box: [0.756, 0.100, 0.4]}, pose: [-0.187, 0.455]}
  - {shape: {box: [0.358, 0.100, 0.4]}, pose: [0.686, 0.455]}
  - {shape: {box: [0.637, 0.100, 0.4]}, pose: [1.315, 0.455]}
  - {shape: {box: [0.337, 0.100, 0.4]}, pose: [2.118, 0.455]}
