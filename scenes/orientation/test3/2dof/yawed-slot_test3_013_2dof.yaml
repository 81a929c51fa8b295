# yawed-slot_test3_013: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent). The 2-DoF twin.
# INFEASIBLE by construction for this 2-DoF disc: the goal yaw 1.078 rad is 2.309 rad from the start yaw -1.231 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000023: agent_radius=0.230 shape=stick aspect=4 object=0.642x0.161 walls=2 clearance=0.045 gap=0.550 slot=0.221 wall_thickness=0.342 yaw=-1.231 goal_yaw=1.078 yaw_tolerance=0.200
name: yawed-slot_test3_013_2dof
bounds: [-3.292, -1.300, 3.292, 1.300]
robot: robots/disc_agent_r230.urdf
agent_start: [-2.427, -0.072]
object:
  shape: {box: [0.642, 0.161, 0.200]}
  start: [-1.852, -0.212, -1.231]
goal: {center: [2.489, -0.728], size: [0.300, 0.300], yaw: 1.078, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.342, 0.550, 0.4]}, pose: [-1.101, -1.025]}
  - {shape: {box: [0.342, 1.058, 0.4]}, pose: [-1.101, 0.001]}
  - {shape: {box: [0.342, 0.604, 0.4]}, pose: [1.151, -0.998]}
  - {shape: {box: [0.342, 1.005, 0.4]}, pose: [1.151, 0.028]}
  - {shape: {box: [0.938, 0.100, 0.4]}, pose: [-2.823, 0.480]}
  - {shape: {box: [0.532, 0.100, 0.4]}, pose: [-1.538, 0.480]}
  - {shape: {box: [0.240, 0.100, 0.4]}, pose: [-0.810, 0.480]}
  - {shape: {box: [1.120, 0.100, 0.4]}, pose: [0.420, 0.480]}
  - {shape: {box: [1.331, 0.100, 0.4]}, pose: [1.988, 0.480]}
  - {shape: {box: [0.089, 0.100, 0.4]}, pose: [3.248, 0.480]}
