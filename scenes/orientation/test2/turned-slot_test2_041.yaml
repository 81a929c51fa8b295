# turned-slot_test2_041: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000046: agent_radius=0.110 bar=0.913x0.121 aspect=7.545 slot=0.177x0.698 yaw=1.112 room=3.018
# feasible by reference: reference: a way with grasp side+ +0.25L, 10 yaw step(s) of 2.5 deg (grid 0.020 m, 3216538 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.091 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.056 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 63.713 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 10 yaw step(s) of 2.5 deg (grid 0.020 m, 3216538 nodes expanded)
name: turned-slot_test2_041
bounds: [-1.659, -2.357, 1.659, 1.659]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [0.884, 1.166]
object: {name: bar, shape: {box: [0.913, 0.121, 0.100]}, start: [0.935, 0.184, 1.112], mass: 0.3}
goal: {center: [0.282, -1.650], size: [0.177, 0.100]}
obstacles:
  - {shape: {box: [3.218, 0.100, 0.300]}, pose: [-0.000, 1.559]}
  - {shape: {box: [0.100, 3.018, 0.300]}, pose: [1.559, -0.000]}
  - {shape: {box: [0.100, 3.018, 0.300]}, pose: [-1.559, -0.000]}
  - {shape: {box: [1.239, 0.798, 0.300]}, pose: [0.990, -1.908]}
  - {shape: {box: [1.803, 0.798, 0.300]}, pose: [-0.708, -1.908]}
  - {shape: {box: [0.177, 0.100, 0.300]}, pose: [0.282, -2.257]}
