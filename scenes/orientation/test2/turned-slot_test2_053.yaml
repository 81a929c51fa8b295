# turned-slot_test2_053: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000060: agent_radius=0.130 bar=1.132x0.140 aspect=8.086 slot=0.182x0.816 yaw=-0.582 room=3.720
# feasible by reference: reference: a way with grasp side+ +0.25L, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 3755259 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.100 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 33.346 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 3755259 nodes expanded)
name: turned-slot_test2_053
bounds: [-2.010, -2.010, 2.010, 2.826]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [1.379, 0.796]
object: {name: bar, shape: {box: [1.132, 0.140, 0.100]}, start: [-0.195, 0.572, -0.582], mass: 0.3}
goal: {center: [0.200, 2.010], size: [0.182, 0.100]}
obstacles:
  - {shape: {box: [3.920, 0.100, 0.300]}, pose: [0.000, -1.910]}
  - {shape: {box: [0.100, 3.720, 0.300]}, pose: [-1.910, 0.000]}
  - {shape: {box: [0.100, 3.720, 0.300]}, pose: [1.910, 0.000]}
  - {shape: {box: [2.069, 0.916, 0.300]}, pose: [-0.926, 2.318]}
  - {shape: {box: [1.669, 0.916, 0.300]}, pose: [1.126, 2.318]}
  - {shape: {box: [0.182, 0.100, 0.300]}, pose: [0.200, 2.726]}
