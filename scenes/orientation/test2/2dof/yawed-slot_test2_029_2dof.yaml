# yawed-slot_test2_029: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.641 rad is 0.544 rad from the start yaw 1.097 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000048: agent_radius=0.230 shape=stick aspect=2 object=0.697x0.349 walls=3 clearance=0.031 gap=0.522 slot=0.409 wall_thickness=0.397 yaw=1.097 goal_yaw=1.641 yaw_tolerance=0.200
name: yawed-slot_test2_029_2dof
bounds: [-4.950, -1.515, 4.950, 1.515]
robot: robots/disc_agent_r230.urdf
agent_start: [-4.317, 0.242]
object:
  shape: {box: [0.697, 0.349, 0.200]}
  start: [-3.861, -0.265, 1.097]
goal: {center: [3.082, -0.775], size: [0.300, 0.300], yaw: 1.641, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.397, 1.361, 0.4]}, pose: [-2.442, -0.835]}
  - {shape: {box: [0.397, 0.411, 0.4]}, pose: [-2.442, 0.460]}
  - {shape: {box: [0.397, 0.329, 0.4]}, pose: [-0.015, -1.351]}
  - {shape: {box: [0.397, 1.443, 0.4]}, pose: [-0.015, -0.056]}
  - {shape: {box: [0.397, 0.410, 0.4]}, pose: [2.342, -1.310]}
  - {shape: {box: [0.397, 1.361, 0.4]}, pose: [2.342, -0.015]}
  - {shape: {box: [0.892, 0.100, 0.4]}, pose: [-4.505, 0.615]}
  - {shape: {box: [0.896, 0.100, 0.4]}, pose: [-3.088, 0.615]}
  - {shape: {box: [0.814, 0.100, 0.4]}, pose: [-1.837, 0.615]}
  - {shape: {box: [0.694, 0.100, 0.4]}, pose: [-0.560, 0.615]}
  - {shape: {box: [0.409, 0.100, 0.4]}, pose: [0.388, 0.615]}
  - {shape: {box: [1.029, 0.100, 0.4]}, pose: [1.629, 0.615]}
  - {shape: {box: [0.141, 0.100, 0.4]}, pose: [2.611, 0.615]}
  - {shape: {box: [1.747, 0.100, 0.4]}, pose: [4.077, 0.615]}
