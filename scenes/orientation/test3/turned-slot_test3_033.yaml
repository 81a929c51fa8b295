# turned-slot_test3_033: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000036: agent_radius=0.180 bar=0.903x0.105 aspect=8.600 slot=0.147x0.684 yaw=-0.737 room=3.234
# feasible by reference: reference: a way with grasp end+, 53 yaw step(s) of 2.5 deg (grid 0.020 m, 14805520 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.082 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 42.227 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 53 yaw step(s) of 2.5 deg (grid 0.020 m, 14805520 nodes expanded)
name: turned-slot_test3_033
bounds: [-1.767, -1.767, 1.767, 2.451]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [0.253, 1.373]
object: {name: bar, shape: {box: [0.903, 0.105, 0.100]}, start: [-0.849, -0.217, 0.737], mass: 0.3}
goal: {center: [0.587, 1.749], size: [0.147, 0.100]}
obstacles:
  - {shape: {box: [3.434, 0.100, 0.300]}, pose: [-0.000, -1.667]}
  - {shape: {box: [0.100, 3.234, 0.300]}, pose: [1.667, 0.000]}
  - {shape: {box: [0.100, 3.234, 0.300]}, pose: [-1.667, 0.000]}
  - {shape: {box: [1.057, 0.784, 0.300]}, pose: [1.189, 2.009]}
  - {shape: {box: [2.231, 0.784, 0.300]}, pose: [-0.602, 2.009]}
  - {shape: {box: [0.147, 0.100, 0.300]}, pose: [0.587, 2.351]}
