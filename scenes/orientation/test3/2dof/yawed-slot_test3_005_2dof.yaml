# yawed-slot_test3_005: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 0.699 rad is 2.652 rad from the start yaw -2.932 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000007: agent_radius=0.120 shape=stick aspect=4 object=0.413x0.103 walls=4 clearance=0.041 gap=0.322 slot=0.163 wall_thickness=0.113 yaw=-2.932 goal_yaw=0.699 yaw_tolerance=0.200
name: yawed-slot_test3_005_2dof
bounds: [-3.996, -0.945, 3.996, 0.945]
robot: robots/disc_agent_r120.urdf
agent_start: [-3.089, -0.201]
object:
  shape: {box: [0.413, 0.103, 0.200]}
  start: [-3.041, -0.001, -2.932]
goal: {center: [2.788, -0.537], size: [0.300, 0.300], yaw: 0.699, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.113, 0.274, 0.4]}, pose: [-2.670, -0.808]}
  - {shape: {box: [0.113, 0.853, 0.4]}, pose: [-2.670, -0.081]}
  - {shape: {box: [0.113, 0.367, 0.4]}, pose: [-1.067, -0.762]}
  - {shape: {box: [0.113, 0.761, 0.4]}, pose: [-1.067, -0.035]}
  - {shape: {box: [0.113, 0.871, 0.4]}, pose: [0.736, -0.509]}
  - {shape: {box: [0.113, 0.256, 0.4]}, pose: [0.736, 0.217]}
  - {shape: {box: [0.113, 0.173, 0.4]}, pose: [2.400, -0.859]}
  - {shape: {box: [0.113, 0.955, 0.4]}, pose: [2.400, -0.132]}
  - {shape: {box: [0.254, 0.100, 0.4]}, pose: [-3.869, 0.295]}
  - {shape: {box: [0.694, 0.100, 0.4]}, pose: [-3.073, 0.295]}
  - {shape: {box: [0.052, 0.100, 0.4]}, pose: [-2.587, 0.295]}
  - {shape: {box: [1.116, 0.100, 0.4]}, pose: [-1.681, 0.295]}
  - {shape: {box: [0.133, 0.100, 0.4]}, pose: [-0.943, 0.295]}
  - {shape: {box: [1.235, 0.100, 0.4]}, pose: [0.063, 0.295]}
  - {shape: {box: [1.061, 0.100, 0.4]}, pose: [1.323, 0.295]}
  - {shape: {box: [0.167, 0.100, 0.4]}, pose: [2.259, 0.295]}
  - {shape: {box: [0.756, 0.100, 0.4]}, pose: [2.834, 0.295]}
  - {shape: {box: [0.462, 0.100, 0.4]}, pose: [3.765, 0.295]}
