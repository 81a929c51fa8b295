# yawed-slot_test3_003: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw -1.594 rad is 2.778 rad from the start yaw 1.911 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000004: agent_radius=0.180 shape=stick aspect=4 object=0.686x0.172 walls=2 clearance=0.040 gap=0.440 slot=0.232 wall_thickness=0.386 yaw=1.911 goal_yaw=-1.594 yaw_tolerance=0.200
name: yawed-slot_test3_003_2dof
bounds: [-3.486, -1.125, 3.486, 1.125]
robot: robots/disc_agent_r180.urdf
agent_start: [-2.290, 0.084]
object:
  shape: {box: [0.686, 0.172, 0.200]}
  start: [-2.049, -0.677, 1.911]
goal: {center: [3.080, 0.058], size: [0.300, 0.300], yaw: -1.594, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.386, 0.572, 0.4]}, pose: [-1.213, -0.839]}
  - {shape: {box: [0.386, 0.776, 0.4]}, pose: [-1.213, 0.067]}
  - {shape: {box: [0.386, 1.040, 0.4]}, pose: [1.153, -0.605]}
  - {shape: {box: [0.386, 0.308, 0.4]}, pose: [1.153, 0.301]}
  - {shape: {box: [0.562, 0.100, 0.4]}, pose: [-3.205, 0.405]}
  - {shape: {box: [1.078, 0.100, 0.4]}, pose: [-1.945, 0.405]}
  - {shape: {box: [1.084, 0.100, 0.4]}, pose: [-0.478, 0.405]}
  - {shape: {box: [0.456, 0.100, 0.4]}, pose: [0.732, 0.405]}
  - {shape: {box: [0.700, 0.100, 0.4]}, pose: [1.696, 0.405]}
  - {shape: {box: [1.000, 0.100, 0.4]}, pose: [2.986, 0.405]}
