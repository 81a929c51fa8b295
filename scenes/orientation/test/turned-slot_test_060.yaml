# turned-slot_test_060: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000066: agent_radius=0.210 bar=0.658x0.074 aspect=8.892 slot=0.124x0.546 yaw=0.542 room=2.766
# feasible by reference: reference: a way with grasp end+, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 5964706 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.067 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 31.054 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 48 yaw step(s) of 2.5 deg (grid 0.020 m, 5964706 nodes expanded)
name: turned-slot_test_060
bounds: [-1.533, -1.533, 1.533, 2.079]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-0.854, -0.341]
object: {name: bar, shape: {box: [0.658, 0.074, 0.100]}, start: [-0.929, -0.963, 0.542], mass: 0.3}
goal: {center: [-0.159, 1.500], size: [0.124, 0.100]}
obstacles:
  - {shape: {box: [2.966, 0.100, 0.300]}, pose: [0.000, -1.433]}
  - {shape: {box: [0.100, 2.766, 0.300]}, pose: [-1.433, 0.000]}
  - {shape: {box: [0.100, 2.766, 0.300]}, pose: [1.433, 0.000]}
  - {shape: {box: [1.262, 0.646, 0.300]}, pose: [-0.852, 1.706]}
  - {shape: {box: [1.580, 0.646, 0.300]}, pose: [0.693, 1.706]}
  - {shape: {box: [0.124, 0.100, 0.300]}, pose: [-0.159, 1.979]}
