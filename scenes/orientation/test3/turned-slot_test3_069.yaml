# turned-slot_test3_069: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000074: agent_radius=0.180 bar=0.949x0.103 aspect=9.214 slot=0.139x0.706 yaw=0.232 room=3.386
# feasible by reference: reference: a way with grasp end+, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 16013054 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.081 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 13.293 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 31 yaw step(s) of 2.5 deg (grid 0.020 m, 16013054 nodes expanded)
name: turned-slot_test3_069
bounds: [-1.843, -2.549, 1.843, 1.843]
robot: robots/disc_agent_yaw_r180.urdf
agent_start: [-0.815, -1.082]
object: {name: bar, shape: {box: [0.949, 0.103, 0.100]}, start: [-0.105, 0.887, 0.232], mass: 0.3}
goal: {center: [0.202, -1.824], size: [0.139, 0.100]}
obstacles:
  - {shape: {box: [3.586, 0.100, 0.300]}, pose: [-0.000, 1.743]}
  - {shape: {box: [0.100, 3.386, 0.300]}, pose: [1.743, -0.000]}
  - {shape: {box: [0.100, 3.386, 0.300]}, pose: [-1.743, -0.000]}
  - {shape: {box: [1.522, 0.806, 0.300]}, pose: [1.032, -2.096]}
  - {shape: {box: [1.926, 0.806, 0.300]}, pose: [-0.830, -2.096]}
  - {shape: {box: [0.139, 0.100, 0.300]}, pose: [0.202, -2.449]}
