# turned-slot_test_037: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000040: agent_radius=0.100 bar=1.093x0.177 aspect=6.175 slot=0.235x0.816 yaw=-0.525 room=3.386
# feasible by reference: reference: a way with grasp side+ +0.25L, 24 yaw step(s) of 2.5 deg (grid 0.020 m, 4359518 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.119 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 30.080 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 24 yaw step(s) of 2.5 deg (grid 0.020 m, 4359518 nodes expanded)
name: turned-slot_test_037
bounds: [-1.843, -2.659, 1.843, 1.843]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-0.000, -1.420]
object: {name: bar, shape: {box: [1.093, 0.177, 0.100]}, start: [0.539, 0.258, 0.525], mass: 0.3}
goal: {center: [-0.219, -1.862], size: [0.235, 0.100]}
obstacles:
  - {shape: {box: [3.586, 0.100, 0.300]}, pose: [0.000, 1.743]}
  - {shape: {box: [0.100, 3.386, 0.300]}, pose: [-1.743, -0.000]}
  - {shape: {box: [0.100, 3.386, 0.300]}, pose: [1.743, -0.000]}
  - {shape: {box: [1.457, 0.916, 0.300]}, pose: [-1.065, -2.151]}
  - {shape: {box: [1.895, 0.916, 0.300]}, pose: [0.846, -2.151]}
  - {shape: {box: [0.235, 0.100, 0.300]}, pose: [-0.219, -2.559]}
