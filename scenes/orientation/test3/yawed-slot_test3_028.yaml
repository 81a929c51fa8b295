# yawed-slot_test3_028: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side+x +0.00, 73 yaw step(s) of 2.5 deg (grid 0.020 m, 980745 nodes expanded)
# needs a turn: the goal yaw 1.811 rad is 1.597 rad from the start yaw -2.875 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000044: agent_radius=0.170 shape=stick aspect=3 object=0.632x0.211 walls=2 clearance=0.034 gap=0.408 slot=0.271 wall_thickness=0.332 yaw=-2.875 goal_yaw=1.811 yaw_tolerance=0.200
name: yawed-slot_test3_028
bounds: [-3.257, -1.055, 3.257, 1.055]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-2.881, -0.349]
object:
  shape: {box: [0.632, 0.211, 0.200]}
  start: [-2.068, -0.014, -2.875]
goal: {center: [2.266, -0.007], size: [0.300, 0.300], yaw: 1.811, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.332, 0.798, 0.4]}, pose: [-1.041, -0.656]}
  - {shape: {box: [0.332, 0.331, 0.4]}, pose: [-1.041, 0.180]}
  - {shape: {box: [0.332, 0.665, 0.4]}, pose: [1.371, -0.722]}
  - {shape: {box: [0.332, 0.464, 0.4]}, pose: [1.371, 0.113]}
  - {shape: {box: [0.316, 0.100, 0.4]}, pose: [-3.099, 0.295]}
  - {shape: {box: [1.326, 0.100, 0.4]}, pose: [-1.870, 0.295]}
  - {shape: {box: [0.702, 0.100, 0.4]}, pose: [-0.524, 0.295]}
  - {shape: {box: [0.970, 0.100, 0.4]}, pose: [0.720, 0.295]}
  - {shape: {box: [0.459, 0.100, 0.4]}, pose: [1.767, 0.295]}
  - {shape: {box: [0.853, 0.100, 0.4]}, pose: [2.831, 0.295]}
