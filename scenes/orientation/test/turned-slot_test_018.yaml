# turned-slot_test_018: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000020: agent_radius=0.100 bar=0.627x0.079 aspect=7.937 slot=0.133x0.534 yaw=-0.690 room=2.342
# feasible by reference: reference: a way with grasp end+, 51 yaw step(s) of 2.5 deg (grid 0.020 m, 7939564 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.070 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 39.534 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 51 yaw step(s) of 2.5 deg (grid 0.020 m, 7939564 nodes expanded)
name: turned-slot_test_018
bounds: [-1.321, -1.321, 1.321, 1.855]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [0.802, 0.668]
object: {name: bar, shape: {box: [0.627, 0.079, 0.100]}, start: [-0.342, -0.372, 0.690], mass: 0.3}
goal: {center: [-0.059, 1.291], size: [0.133, 0.100]}
obstacles:
  - {shape: {box: [2.542, 0.100, 0.300]}, pose: [-0.000, -1.221]}
  - {shape: {box: [0.100, 2.342, 0.300]}, pose: [1.221, 0.000]}
  - {shape: {box: [0.100, 2.342, 0.300]}, pose: [-1.221, 0.000]}
  - {shape: {box: [1.264, 0.634, 0.300]}, pose: [0.639, 1.488]}
  - {shape: {box: [1.146, 0.634, 0.300]}, pose: [-0.698, 1.488]}
  - {shape: {box: [0.133, 0.100, 0.300]}, pose: [-0.059, 1.755]}
