# turned-slot_test_007: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000008: agent_radius=0.170 bar=1.124x0.199 aspect=5.648 slot=0.253x0.842 yaw=-0.920 room=3.910
# feasible by reference: reference: a way with grasp end-, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 21237680 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.130 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 52.712 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 57 yaw step(s) of 2.5 deg (grid 0.020 m, 21237680 nodes expanded)
name: turned-slot_test_007
bounds: [-2.105, -2.105, 2.105, 2.947]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-0.261, 0.069]
object: {name: bar, shape: {box: [1.124, 0.199, 0.100]}, start: [-1.094, -1.324, -0.920], mass: 0.3}
goal: {center: [-0.510, 2.135], size: [0.253, 0.100]}
obstacles:
  - {shape: {box: [4.110, 0.100, 0.300]}, pose: [0.000, -2.005]}
  - {shape: {box: [0.100, 3.910, 0.300]}, pose: [-2.005, 0.000]}
  - {shape: {box: [0.100, 3.910, 0.300]}, pose: [2.005, 0.000]}
  - {shape: {box: [1.419, 0.942, 0.300]}, pose: [-1.346, 2.426]}
  - {shape: {box: [2.439, 0.942, 0.300]}, pose: [0.836, 2.426]}
  - {shape: {box: [0.253, 0.100, 0.300]}, pose: [-0.510, 2.847]}
