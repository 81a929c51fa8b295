# yawed-slot_test3_004: orientation test3 problem of `regrasp scenes --family yawed-slot --set test3` (the slot family at random yaw, the yaw disc agent).
# feasible by reference: a way with grasp part1 side-x +0.25, 117 yaw step(s) of 2.5 deg (grid 0.020 m, 2145105 nodes expanded)
# needs a turn: the goal yaw -2.434 rad is 2.538 rad from the start yaw 0.104 rad, more than its tolerance 0.200 rad; a 2-DoF disc keeps the yaw of what it carries
# yawed-slot seed 3000006: agent_radius=0.160 shape=stick aspect=2 object=0.431x0.216 walls=4 clearance=0.021 gap=0.362 slot=0.276 wall_thickness=0.131 yaw=0.104 goal_yaw=-2.434 yaw_tolerance=0.200
name: yawed-slot_test3_004
bounds: [-4.237, -1.075, 4.237, 1.075]
robot: robots/disc_agent_yaw_r160.urdf
agent_start: [-3.537, -0.334]
object:
  shape: {box: [0.431, 0.216, 0.200]}
  start: [-3.148, -0.882, 0.104]
goal: {center: [3.492, -0.777], size: [0.300, 0.300], yaw: -2.434, yaw_tolerance: 0.200}
obstacles:
  - {shape: {box: [0.131, 0.609, 0.4]}, pose: [-2.542, -0.771]}
  - {shape: {box: [0.131, 0.565, 0.4]}, pose: [-2.542, 0.092]}
  - {shape: {box: [0.131, 0.647, 0.4]}, pose: [-0.981, -0.752]}
  - {shape: {box: [0.131, 0.527, 0.4]}, pose: [-0.981, 0.111]}
  - {shape: {box: [0.131, 0.348, 0.4]}, pose: [0.580, -0.901]}
  - {shape: {box: [0.131, 0.826, 0.4]}, pose: [0.580, -0.038]}
  - {shape: {box: [0.131, 0.170, 0.4]}, pose: [2.562, -0.990]}
  - {shape: {box: [0.131, 1.004, 0.4]}, pose: [2.562, -0.127]}
  - {shape: {box: [0.182, 0.100, 0.4]}, pose: [-4.146, 0.325]}
  - {shape: {box: [1.086, 0.100, 0.4]}, pose: [-3.150, 0.325]}
  - {shape: {box: [0.867, 0.100, 0.4]}, pose: [-2.042, 0.325]}
  - {shape: {box: [0.201, 0.100, 0.4]}, pose: [-1.147, 0.325]}
  - {shape: {box: [0.409, 0.100, 0.4]}, pose: [-0.711, 0.325]}
  - {shape: {box: [0.659, 0.100, 0.4]}, pose: [0.185, 0.325]}
  - {shape: {box: [0.231, 0.100, 0.4]}, pose: [0.761, 0.325]}
  - {shape: {box: [1.257, 0.100, 0.4]}, pose: [1.867, 0.325]}
  - {shape: {box: [0.482, 0.100, 0.4]}, pose: [2.868, 0.325]}
  - {shape: {box: [0.766, 0.100, 0.4]}, pose: [3.854, 0.325]}
