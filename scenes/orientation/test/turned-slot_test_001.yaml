# turned-slot_test_001: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000001: agent_radius=0.110 bar=0.791x0.142 aspect=5.570 slot=0.188x0.647 yaw=-1.059 room=2.988
# feasible by reference: reference: a way with grasp end+, 60 yaw step(s) of 2.5 deg (grid 0.020 m, 13327483 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.101 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 60.676 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 60 yaw step(s) of 2.5 deg (grid 0.020 m, 13327483 nodes expanded)
name: turned-slot_test_001
bounds: [-1.644, -1.644, 1.644, 2.291]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [0.932, -0.546]
object: {name: bar, shape: {box: [0.791, 0.142, 0.100]}, start: [0.331, -0.789, 1.059], mass: 0.3}
goal: {center: [-0.093, 1.645], size: [0.188, 0.100]}
obstacles:
  - {shape: {box: [3.188, 0.100, 0.300]}, pose: [-0.000, -1.544]}
  - {shape: {box: [0.100, 2.988, 0.300]}, pose: [1.544, 0.000]}
  - {shape: {box: [0.100, 2.988, 0.300]}, pose: [-1.544, 0.000]}
  - {shape: {box: [1.593, 0.747, 0.300]}, pose: [0.798, 1.868]}
  - {shape: {box: [1.407, 0.747, 0.300]}, pose: [-0.891, 1.868]}
  - {shape: {box: [0.188, 0.100, 0.300]}, pose: [-0.093, 2.191]}
