# turned-slot_test_011: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000012: agent_radius=0.100 bar=0.667x0.074 aspect=9.014 slot=0.124x0.551 yaw=-0.571 room=2.458
# feasible by reference: reference: a way with grasp end+, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 8378078 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.067 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 32.716 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 8378078 nodes expanded)
name: turned-slot_test_011
bounds: [-1.379, -1.379, 1.379, 1.930]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [0.157, -0.605]
object: {name: bar, shape: {box: [0.667, 0.074, 0.100]}, start: [0.671, 0.420, 0.571], mass: 0.3}
goal: {center: [0.574, 1.346], size: [0.124, 0.100]}
obstacles:
  - {shape: {box: [2.658, 0.100, 0.300]}, pose: [-0.000, -1.279]}
  - {shape: {box: [0.100, 2.458, 0.300]}, pose: [1.279, 0.000]}
  - {shape: {box: [0.100, 2.458, 0.300]}, pose: [-1.279, 0.000]}
  - {shape: {box: [0.693, 0.651, 0.300]}, pose: [0.983, 1.555]}
  - {shape: {box: [1.841, 0.651, 0.300]}, pose: [-0.409, 1.555]}
  - {shape: {box: [0.124, 0.100, 0.300]}, pose: [0.574, 1.830]}
