# turned-slot_test_048: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000054: agent_radius=0.120 bar=0.781x0.132 aspect=5.917 slot=0.172x0.637 yaw=0.510 room=2.676
# feasible by reference: reference: a way with grasp end+, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 9290205 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.096 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 29.221 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 9290205 nodes expanded)
name: turned-slot_test_048
bounds: [-1.488, -2.125, 1.488, 1.488]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [-1.056, -0.556]
object: {name: bar, shape: {box: [0.781, 0.132, 0.100]}, start: [0.343, -0.031, -0.510], mass: 0.3}
goal: {center: [0.653, -1.484], size: [0.172, 0.100]}
obstacles:
  - {shape: {box: [2.876, 0.100, 0.300]}, pose: [0.000, 1.388]}
  - {shape: {box: [0.100, 2.676, 0.300]}, pose: [-1.388, -0.000]}
  - {shape: {box: [0.100, 2.676, 0.300]}, pose: [1.388, -0.000]}
  - {shape: {box: [2.005, 0.737, 0.300]}, pose: [-0.436, -1.707]}
  - {shape: {box: [0.699, 0.737, 0.300]}, pose: [1.089, -1.707]}
  - {shape: {box: [0.172, 0.100, 0.300]}, pose: [0.653, -2.025]}
