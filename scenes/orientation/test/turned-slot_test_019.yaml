# turned-slot_test_019: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000021: agent_radius=0.210 bar=0.780x0.083 aspect=9.398 slot=0.127x0.612 yaw=0.550 room=2.836
# feasible by reference: reference: a way with grasp end+, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 5759227 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.072 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 31.513 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 23 yaw step(s) of 2.5 deg (grid 0.020 m, 5759227 nodes expanded)
name: turned-slot_test_019
bounds: [-1.568, -2.180, 1.568, 1.568]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-0.820, -0.313]
object: {name: bar, shape: {box: [0.780, 0.083, 0.100]}, start: [-0.846, 0.824, 0.550], mass: 0.3}
goal: {center: [0.074, -1.540], size: [0.127, 0.100]}
obstacles:
  - {shape: {box: [3.036, 0.100, 0.300]}, pose: [-0.000, 1.468]}
  - {shape: {box: [0.100, 2.836, 0.300]}, pose: [1.468, -0.000]}
  - {shape: {box: [0.100, 2.836, 0.300]}, pose: [-1.468, -0.000]}
  - {shape: {box: [1.381, 0.712, 0.300]}, pose: [0.828, -1.774]}
  - {shape: {box: [1.529, 0.712, 0.300]}, pose: [-0.754, -1.774]}
  - {shape: {box: [0.127, 0.100, 0.300]}, pose: [0.074, -2.080]}
