# yawed-slot_test2_013: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.879 rad is 1.732 rad from the start yaw 2.611 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000026: agent_radius=0.110 shape=stick aspect=4 object=0.447x0.112 walls=3 clearance=0.040 gap=0.300 slot=0.172 wall_thickness=0.147 yaw=2.611 goal_yaw=0.879 yaw_tolerance=0.200
name: yawed-slot_test2_013_2dof
bounds: [-3.175, -1.075, 3.175, 1.075]
robot: robots/disc_agent_r110.urdf
agent_start: [-2.808, -0.087]
object:
  shape: {box: [0.447, 0.112, 0.200]}
  start: [-2.665, -0.720, 2.611]
goal: {center: [2.368, -0.688], size: [0.300, 0.300], yaw: 0.879, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.147, 0.537, 0.4]}, pose: [-1.712, -0.806]}
  - {shape: {box: [0.147, 0.871, 0.4]}, pose: [-1.712, 0.070]}
  - {shape: {box: [0.147, 1.099, 0.4]}, pose: [0.055, -0.525]}
  - {shape: {box: [0.147, 0.309, 0.4]}, pose: [0.055, 0.351]}
  - {shape: {box: [0.147, 0.882, 0.4]}, pose: [1.642, -0.634]}
  - {shape: {box: [0.147, 0.526, 0.4]}, pose: [1.642, 0.242]}
  - {shape: {box: [0.460, 0.100, 0.4]}, pose: [-2.946, 0.455]}
  - {shape: {box: [0.630, 0.100, 0.4]}, pose: [-2.101, 0.455]}
  - {shape: {box: [1.026, 0.100, 0.4]}, pose: [-1.126, 0.455]}
  - {shape: {box: [0.294, 0.100, 0.4]}, pose: [-0.166, 0.455]}
  - {shape: {box: [0.766, 0.100, 0.4]}, pose: [0.512, 0.455]}
  - {shape: {box: [0.374, 0.100, 0.4]}, pose: [1.382, 0.455]}
  - {shape: {box: [0.524, 0.100, 0.4]}, pose: [1.978, 0.455]}
  - {shape: {box: [0.636, 0.100, 0.4]}, pose: [2.857, 0.455]}
