# turned-slot_test2_017: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000019: agent_radius=0.250 bar=1.027x0.231 aspect=4.446 slot=0.279x0.810 yaw=-0.639 room=3.660
# feasible by reference: reference: a way with grasp end+, 21 yaw step(s) of 2.5 deg (grid 0.020 m, 16136503 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.146 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.048 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 36.612 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 21 yaw step(s) of 2.5 deg (grid 0.020 m, 16136503 nodes expanded)
name: turned-slot_test2_017
bounds: [-1.980, -2.790, 1.980, 1.980]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [-0.103, 0.626]
object: {name: bar, shape: {box: [1.027, 0.231, 0.100]}, start: [-0.906, -0.438, 0.639], mass: 0.3}
goal: {center: [-0.221, -2.026], size: [0.279, 0.100]}
obstacles:
  - {shape: {box: [3.860, 0.100, 0.300]}, pose: [0.000, 1.880]}
  - {shape: {box: [0.100, 3.660, 0.300]}, pose: [-1.880, -0.000]}
  - {shape: {box: [0.100, 3.660, 0.300]}, pose: [1.880, -0.000]}
  - {shape: {box: [1.570, 0.910, 0.300]}, pose: [-1.145, -2.285]}
  - {shape: {box: [2.012, 0.910, 0.300]}, pose: [0.924, -2.285]}
  - {shape: {box: [0.279, 0.100, 0.300]}, pose: [-0.221, -2.690]}
