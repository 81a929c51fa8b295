# yawed-slot_dev_003: orientation dev problem of `regrasp scenes --family yawed-slot --set dev` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.090 rad is 0.440 rad from the start yaw -0.650 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3: agent_radius=0.230 shape=stick aspect=3 object=0.825x0.275 walls=2 clearance=0.030 gap=0.520 slot=0.335 wall_thickness=0.525 yaw=-0.650 goal_yaw=-1.090 yaw_tolerance=0.200
name: yawed-slot_dev_003_2dof
bounds: [-3.820, -1.385, 3.820, 1.385]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.465, -0.280]
object:
  shape: {box: [0.825, 0.275, 0.200]}
  start: [-2.603, -0.689, -0.650]
goal: {center: [2.550, 0.069], size: [0.300, 0.300], yaw: -1.090, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.525, 1.046, 0.4]}, pose: [-1.498, -0.862]}
  - {shape: {box: [0.525, 0.509, 0.4]}, pose: [-1.498, 0.251]}
  - {shape: {box: [0.525, 0.334, 0.4]}, pose: [1.177, -1.218]}
  - {shape: {box: [0.525, 1.222, 0.4]}, pose: [1.177, -0.106]}
  - {shape: {box: [0.650, 0.100, 0.4]}, pose: [-3.495, 0.455]}
  - {shape: {box: [0.890, 0.100, 0.4]}, pose: [-2.205, 0.455]}
  - {shape: {box: [0.740, 0.100, 0.4]}, pose: [-0.865, 0.455]}
  - {shape: {box: [0.890, 0.100, 0.4]}, pose: [0.470, 0.455]}
  - {shape: {box: [0.350, 0.100, 0.4]}, pose: [1.615, 0.455]}
  - {shape: {box: [1.510, 0.100, 0.4]}, pose: [3.065, 0.455]}
