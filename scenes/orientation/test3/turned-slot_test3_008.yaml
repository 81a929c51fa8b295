# turned-slot_test3_008: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000008: agent_radius=0.250 bar=1.068x0.126 aspect=8.476 slot=0.168x0.777 yaw=-0.172 room=3.478
# feasible by reference: reference: a way with grasp end-, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 15015067 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.093 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.042 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 9.855 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 15015067 nodes expanded)
name: turned-slot_test3_008
bounds: [-1.889, -1.889, 1.889, 2.666]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [0.032, 1.011]
object: {name: bar, shape: {box: [1.068, 0.126, 0.100]}, start: [0.730, 0.157, 0.172], mass: 0.3}
goal: {center: [0.484, 1.882], size: [0.168, 0.100]}
obstacles:
  - {shape: {box: [3.678, 0.100, 0.300]}, pose: [-0.000, -1.789]}
  - {shape: {box: [0.100, 3.478, 0.300]}, pose: [1.789, 0.000]}
  - {shape: {box: [0.100, 3.478, 0.300]}, pose: [-1.789, 0.000]}
  - {shape: {box: [1.271, 0.877, 0.300]}, pose: [1.204, 2.178]}
  - {shape: {box: [2.239, 0.877, 0.300]}, pose: [-0.720, 2.178]}
  - {shape: {box: [0.168, 0.100, 0.300]}, pose: [0.484, 2.566]}
