# yawed-slot_test3_019: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.383 rad is 0.704 rad from the start yaw 2.087 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000032: agent_radius=0.150 shape=stick aspect=3 object=0.550x0.183 walls=4 clearance=0.047 gap=0.394 slot=0.243 wall_thickness=0.250 yaw=2.087 goal_yaw=1.383 yaw_tolerance=0.200
name: yawed-slot_test3_019_2dof
bounds: [-4.795, -1.065, 4.795, 1.065]
robot: robots/disc_agent_r150.urdf
agent_start: [-3.955, -0.711]
object:
  shape: {box: [0.550, 0.183, 0.200]}
  start: [-3.407, -0.374, 2.087]
goal: {center: [3.614, -0.686], size: [0.300, 0.300], yaw: 1.383, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.250, 0.394, 0.4]}, pose: [-2.870, -0.868]}
  - {shape: {box: [0.250, 0.714, 0.4]}, pose: [-2.870, -0.072]}
  - {shape: {box: [0.250, 0.774, 0.4]}, pose: [-0.770, -0.678]}
  - {shape: {box: [0.250, 0.334, 0.4]}, pose: [-0.770, 0.118]}
  - {shape: {box: [0.250, 0.281, 0.4]}, pose: [1.220, -0.925]}
  - {shape: {box: [0.250, 0.827, 0.4]}, pose: [1.220, -0.128]}
  - {shape: {box: [0.250, 0.615, 0.4]}, pose: [3.050, -0.757]}
  - {shape: {box: [0.250, 0.492, 0.4]}, pose: [3.050, 0.039]}
  - {shape: {box: [0.235, 0.100, 0.4]}, pose: [-4.678, 0.235]}
  - {shape: {box: [1.171, 0.100, 0.4]}, pose: [-3.580, 0.235]}
  - {shape: {box: [0.993, 0.100, 0.4]}, pose: [-2.248, 0.235]}
  - {shape: {box: [0.463, 0.100, 0.4]}, pose: [-1.126, 0.235]}
  - {shape: {box: [0.404, 0.100, 0.4]}, pose: [-0.443, 0.235]}
  - {shape: {box: [0.942, 0.100, 0.4]}, pose: [0.624, 0.235]}
  - {shape: {box: [0.613, 0.100, 0.4]}, pose: [1.652, 0.235]}
  - {shape: {box: [0.573, 0.100, 0.4]}, pose: [2.639, 0.235]}
  - {shape: {box: [0.095, 0.100, 0.4]}, pose: [3.223, 0.235]}
  - {shape: {box: [1.131, 0.100, 0.4]}, pose: [4.229, 0.235]}
