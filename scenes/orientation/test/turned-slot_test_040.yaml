# turned-slot_test_040: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000043: agent_radius=0.120 bar=0.832x0.084 aspect=9.905 slot=0.130x0.638 yaw=-0.083 room=2.946
# feasible by reference: reference: a way with grasp side+ +0.25L, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2564694 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.072 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 4.756 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 35 yaw step(s) of 2.5 deg (grid 0.020 m, 2564694 nodes expanded)
name: turned-slot_test_040
bounds: [-1.623, -1.623, 1.623, 2.261]
robot: robots/disc_agent_yaw_r120.urdf
agent_start: [0.323, -0.099]
object: {name: bar, shape: {box: [0.832, 0.084, 0.100]}, start: [0.891, 0.728, -0.083], mass: 0.3}
goal: {center: [-0.075, 1.595], size: [0.130, 0.100]}
obstacles:
  - {shape: {box: [3.146, 0.100, 0.300]}, pose: [0.000, -1.523]}
  - {shape: {box: [0.100, 2.946, 0.300]}, pose: [-1.523, 0.000]}
  - {shape: {box: [0.100, 2.946, 0.300]}, pose: [1.523, 0.000]}
  - {shape: {box: [1.433, 0.738, 0.300]}, pose: [-0.857, 1.842]}
  - {shape: {box: [1.583, 0.738, 0.300]}, pose: [0.782, 1.842]}
  - {shape: {box: [0.130, 0.100, 0.300]}, pose: [-0.075, 2.161]}
