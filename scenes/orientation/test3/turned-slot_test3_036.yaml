# turned-slot_test3_036: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000039: agent_radius=0.250 bar=0.860x0.087 aspect=9.885 slot=0.139x0.654 yaw=0.541 room=3.438
# feasible by reference: reference: a way with grasp end+, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 16406229 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.074 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 30.997 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 16406229 nodes expanded)
name: turned-slot_test3_036
bounds: [-1.869, -2.523, 1.869, 1.869]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.817, -1.282]
object: {name: bar, shape: {box: [0.860, 0.087, 0.100]}, start: [0.721, 0.020, -0.541], mass: 0.3}
goal: {center: [-0.363, -1.843], size: [0.139, 0.100]}
obstacles:
  - {shape: {box: [3.638, 0.100, 0.300]}, pose: [0.000, 1.769]}
  - {shape: {box: [0.100, 3.438, 0.300]}, pose: [-1.769, -0.000]}
  - {shape: {box: [0.100, 3.438, 0.300]}, pose: [1.769, -0.000]}
  - {shape: {box: [1.387, 0.754, 0.300]}, pose: [-1.126, -2.096]}
  - {shape: {box: [2.113, 0.754, 0.300]}, pose: [0.763, -2.096]}
  - {shape: {box: [0.139, 0.100, 0.300]}, pose: [-0.363, -2.423]}
