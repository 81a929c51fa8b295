# turned-slot_test2_005: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000006: agent_radius=0.210 bar=0.877x0.156 aspect=5.622 slot=0.200x0.697 yaw=-0.242 room=3.302
# feasible by reference: reference: a way with grasp end-, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 14715636 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.108 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 13.866 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 30 yaw step(s) of 2.5 deg (grid 0.020 m, 14715636 nodes expanded)
name: turned-slot_test2_005
bounds: [-1.801, -1.801, 1.801, 2.498]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-1.356, -0.951]
object: {name: bar, shape: {box: [0.877, 0.156, 0.100]}, start: [0.798, -0.421, 0.242], mass: 0.3}
goal: {center: [-0.060, 1.809], size: [0.200, 0.100]}
obstacles:
  - {shape: {box: [3.502, 0.100, 0.300]}, pose: [-0.000, -1.701]}
  - {shape: {box: [0.100, 3.302, 0.300]}, pose: [1.701, 0.000]}
  - {shape: {box: [0.100, 3.302, 0.300]}, pose: [-1.701, 0.000]}
  - {shape: {box: [1.711, 0.797, 0.300]}, pose: [0.896, 2.050]}
  - {shape: {box: [1.591, 0.797, 0.300]}, pose: [-0.956, 2.050]}
  - {shape: {box: [0.200, 0.100, 0.300]}, pose: [-0.060, 2.398]}
