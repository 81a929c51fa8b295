# turned-slot_test3_001: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000001: agent_radius=0.240 bar=0.650x0.077 aspect=8.442 slot=0.115x0.544 yaw=-0.406 room=2.792
# feasible by reference: reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 8693876 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.069 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 23.262 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 8693876 nodes expanded)
name: turned-slot_test3_001
bounds: [-1.546, -2.090, 1.546, 1.546]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [0.229, -0.786]
object: {name: bar, shape: {box: [0.650, 0.077, 0.100]}, start: [-0.933, 0.703, 0.406], mass: 0.3}
goal: {center: [-0.349, -1.515], size: [0.115, 0.100]}
obstacles:
  - {shape: {box: [2.992, 0.100, 0.300]}, pose: [0.000, 1.446]}
  - {shape: {box: [0.100, 2.792, 0.300]}, pose: [-1.446, -0.000]}
  - {shape: {box: [0.100, 2.792, 0.300]}, pose: [1.446, -0.000]}
  - {shape: {box: [1.090, 0.644, 0.300]}, pose: [-0.951, -1.718]}
  - {shape: {box: [1.788, 0.644, 0.300]}, pose: [0.602, -1.718]}
  - {shape: {box: [0.115, 0.100, 0.300]}, pose: [-0.349, -1.990]}
