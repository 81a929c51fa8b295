# turned-slot_test2_037: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000042: agent_radius=0.130 bar=0.962x0.105 aspect=9.162 slot=0.163x0.713 yaw=0.653 room=3.096
# feasible by reference: reference: a way with grasp side+ +0.25L, 21 yaw step(s) of 2.5 deg (grid 0.020 m, 3492675 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.082 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 37.414 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 21 yaw step(s) of 2.5 deg (grid 0.020 m, 3492675 nodes expanded)
name: turned-slot_test2_037
bounds: [-1.698, -1.698, 1.698, 2.411]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [0.744, -0.435]
object: {name: bar, shape: {box: [0.962, 0.105, 0.100]}, start: [0.052, -0.705, -0.653], mass: 0.3}
goal: {center: [-0.162, 1.680], size: [0.163, 0.100]}
obstacles:
  - {shape: {box: [3.296, 0.100, 0.300]}, pose: [-0.000, -1.598]}
  - {shape: {box: [0.100, 3.096, 0.300]}, pose: [1.598, 0.000]}
  - {shape: {box: [0.100, 3.096, 0.300]}, pose: [-1.598, 0.000]}
  - {shape: {box: [1.729, 0.813, 0.300]}, pose: [0.784, 1.955]}
  - {shape: {box: [1.405, 0.813, 0.300]}, pose: [-0.946, 1.955]}
  - {shape: {box: [0.163, 0.100, 0.300]}, pose: [-0.162, 2.311]}
