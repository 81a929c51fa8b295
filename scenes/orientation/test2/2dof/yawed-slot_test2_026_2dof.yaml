# yawed-slot_test2_026: orientation test2 problem of `regrasp scenes --family yawed-slot --set test2` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.848 rad is 2.787 rad from the start yaw -0.939 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 2000044: agent_radius=0.160 shape=stick aspect=2 object=0.430x0.215 walls=2 clearance=0.025 gap=0.370 slot=0.275 wall_thickness=0.130 yaw=-0.939 goal_yaw=1.848 yaw_tolerance=0.200
name: yawed-slot_test2_026_2dof
bounds: [-2.565, -1.105, 2.565, 1.105]
robot: robots/disc_agent_r160.urdf
agent_start: [-1.943, -0.422]
object:
  shape: {box: [0.430, 0.215, 0.200]}
  start: [-1.435, -0.674, -0.939]
goal: {center: [1.222, -0.314], size: [0.300, 0.300], yaw: 1.848, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.130, 0.126, 0.4]}, pose: [-1.070, -1.042]}
  - {shape: {box: [0.130, 1.260, 0.4]}, pose: [-1.070, -0.075]}
  - {shape: {box: [0.130, 0.466, 0.4]}, pose: [0.880, -0.872]}
  - {shape: {box: [0.130, 0.919, 0.4]}, pose: [0.880, 0.096]}
  - {shape: {box: [0.118, 0.100, 0.4]}, pose: [-2.506, 0.505]}
  - {shape: {box: [0.942, 0.100, 0.4]}, pose: [-1.606, 0.505]}
  - {shape: {box: [0.492, 0.100, 0.4]}, pose: [-0.759, 0.505]}
  - {shape: {box: [0.958, 0.100, 0.4]}, pose: [0.336, 0.505]}
  - {shape: {box: [0.809, 0.100, 0.4]}, pose: [1.349, 0.505]}
  - {shape: {box: [0.441, 0.100, 0.4]}, pose: [2.344, 0.505]}
