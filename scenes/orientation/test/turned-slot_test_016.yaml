# turned-slot_test_016: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000017: agent_radius=0.220 bar=1.188x0.121 aspect=9.818 slot=0.177x0.835 yaw=-0.372 room=3.902
# feasible by reference: reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 20323200 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.091 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.056 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 21.314 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 27 yaw step(s) of 2.5 deg (grid 0.020 m, 20323200 nodes expanded)
name: turned-slot_test_016
bounds: [-2.101, -2.101, 2.101, 2.936]
robot: robots/disc_agent_yaw_r220.urdf
agent_start: [1.122, 0.139]
object: {name: bar, shape: {box: [1.188, 0.121, 0.100]}, start: [-0.368, 0.511, -0.372], mass: 0.3}
goal: {center: [-0.809, 2.092], size: [0.177, 0.100]}
obstacles:
  - {shape: {box: [4.102, 0.100, 0.300]}, pose: [0.000, -2.001]}
  - {shape: {box: [0.100, 3.902, 0.300]}, pose: [-2.001, 0.000]}
  - {shape: {box: [0.100, 3.902, 0.300]}, pose: [2.001, 0.000]}
  - {shape: {box: [1.154, 0.935, 0.300]}, pose: [-1.474, 2.419]}
  - {shape: {box: [2.772, 0.935, 0.300]}, pose: [0.665, 2.419]}
  - {shape: {box: [0.177, 0.100, 0.300]}, pose: [-0.809, 2.836]}
