# turned-slot_test2_029: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000033: agent_radius=0.110 bar=0.868x0.094 aspect=9.234 slot=0.138x0.661 yaw=0.886 room=3.168
# feasible by reference: reference: a way with grasp side+ +0.25L, 56 yaw step(s) of 2.5 deg (grid 0.020 m, 4374250 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.077 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 50.764 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 56 yaw step(s) of 2.5 deg (grid 0.020 m, 4374250 nodes expanded)
name: turned-slot_test2_029
bounds: [-1.734, -2.395, 1.734, 1.734]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [-0.085, -0.843]
object: {name: bar, shape: {box: [0.868, 0.094, 0.100]}, start: [-0.134, 0.876, -0.886], mass: 0.3}
goal: {center: [-0.098, -1.711], size: [0.138, 0.100]}
obstacles:
  - {shape: {box: [3.368, 0.100, 0.300]}, pose: [0.000, 1.634]}
  - {shape: {box: [0.100, 3.168, 0.300]}, pose: [-1.634, -0.000]}
  - {shape: {box: [0.100, 3.168, 0.300]}, pose: [1.634, -0.000]}
  - {shape: {box: [1.517, 0.761, 0.300]}, pose: [-0.926, -1.965]}
  - {shape: {box: [1.713, 0.761, 0.300]}, pose: [0.828, -1.965]}
  - {shape: {box: [0.138, 0.100, 0.300]}, pose: [-0.098, -2.295]}
