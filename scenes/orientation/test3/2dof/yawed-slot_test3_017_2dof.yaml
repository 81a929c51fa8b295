# yawed-slot_test3_017: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 2.204 rad is 2.561 rad from the start yaw -0.357 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000029: agent_radius=0.100 shape=stick aspect=5 object=0.373x0.075 walls=4 clearance=0.020 gap=0.240 slot=0.135 wall_thickness=0.073 yaw=-0.357 goal_yaw=2.204 yaw_tolerance=0.200
name: yawed-slot_test3_017_2dof
bounds: [-3.511, -0.970, 3.511, 0.970]
robot: robots/disc_agent_r100.urdf
agent_start: [-2.409, -0.561]
object:
  shape: {box: [0.373, 0.075, 0.200]}
  start: [-2.501, -0.276, -0.357]
goal: {center: [2.879, -0.258], size: [0.300, 0.300], yaw: 2.204, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.073, 0.709, 0.4]}, pose: [-1.905, -0.616]}
  - {shape: {box: [0.073, 0.467, 0.4]}, pose: [-1.905, 0.107]}
  - {shape: {box: [0.073, 0.167, 0.4]}, pose: [-0.431, -0.886]}
  - {shape: {box: [0.073, 1.008, 0.4]}, pose: [-0.431, -0.164]}
  - {shape: {box: [0.073, 0.210, 0.4]}, pose: [0.891, -0.865]}
  - {shape: {box: [0.073, 0.966, 0.4]}, pose: [0.891, -0.143]}
  - {shape: {box: [0.073, 0.725, 0.4]}, pose: [2.264, -0.608]}
  - {shape: {box: [0.073, 0.451, 0.4]}, pose: [2.264, 0.115]}
  - {shape: {box: [0.978, 0.100, 0.4]}, pose: [-3.022, 0.290]}
  - {shape: {box: [0.352, 0.100, 0.4]}, pose: [-2.117, 0.290]}
  - {shape: {box: [0.698, 0.100, 0.4]}, pose: [-1.519, 0.290]}
  - {shape: {box: [0.462, 0.100, 0.4]}, pose: [-0.699, 0.290]}
  - {shape: {box: [0.762, 0.100, 0.4]}, pose: [-0.014, 0.290]}
  - {shape: {box: [0.248, 0.100, 0.4]}, pose: [0.731, 0.290]}
  - {shape: {box: [0.140, 0.100, 0.4]}, pose: [0.998, 0.290]}
  - {shape: {box: [0.920, 0.100, 0.4]}, pose: [1.768, 0.290]}
  - {shape: {box: [0.235, 0.100, 0.4]}, pose: [2.418, 0.290]}
  - {shape: {box: [0.735, 0.100, 0.4]}, pose: [3.144, 0.290]}
