# turned-slot_test_020: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000022: agent_radius=0.110 bar=1.158x0.118 aspect=9.814 slot=0.176x0.818 yaw=0.151 room=3.746
# feasible by reference: reference: a way with grasp side+ +0.25L, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 5692404 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.089 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 8.652 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 5692404 nodes expanded)
name: turned-slot_test_020
bounds: [-2.023, -2.023, 2.023, 2.841]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [0.553, -0.287]
object: {name: bar, shape: {box: [1.158, 0.118, 0.100]}, start: [-0.241, -1.224, 0.151], mass: 0.3}
goal: {center: [-0.588, 2.012], size: [0.176, 0.100]}
obstacles:
  - {shape: {box: [3.946, 0.100, 0.300]}, pose: [0.000, -1.923]}
  - {shape: {box: [0.100, 3.746, 0.300]}, pose: [-1.923, 0.000]}
  - {shape: {box: [0.100, 3.746, 0.300]}, pose: [1.923, 0.000]}
  - {shape: {box: [1.297, 0.918, 0.300]}, pose: [-1.325, 2.332]}
  - {shape: {box: [2.473, 0.918, 0.300]}, pose: [0.737, 2.332]}
  - {shape: {box: [0.176, 0.100, 0.300]}, pose: [-0.588, 2.741]}
