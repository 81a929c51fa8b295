# turned-slot_test3_027: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000029: agent_radius=0.240 bar=1.084x0.164 aspect=6.610 slot=0.208x0.804 yaw=-0.599 room=3.434
# feasible by reference: reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 14217603 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.112 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 34.320 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 14217603 nodes expanded)
name: turned-slot_test3_027
bounds: [-1.867, -1.867, 1.867, 2.671]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [0.802, -0.931]
object: {name: bar, shape: {box: [1.084, 0.164, 0.100]}, start: [-0.435, -0.186, 0.599], mass: 0.3}
goal: {center: [0.585, 1.879], size: [0.208, 0.100]}
obstacles:
  - {shape: {box: [3.634, 0.100, 0.300]}, pose: [-0.000, -1.767]}
  - {shape: {box: [0.100, 3.434, 0.300]}, pose: [1.767, 0.000]}
  - {shape: {box: [0.100, 3.434, 0.300]}, pose: [-1.767, 0.000]}
  - {shape: {box: [1.128, 0.904, 0.300]}, pose: [1.253, 2.169]}
  - {shape: {box: [2.298, 0.904, 0.300]}, pose: [-0.668, 2.169]}
  - {shape: {box: [0.208, 0.100, 0.300]}, pose: [0.585, 2.571]}
