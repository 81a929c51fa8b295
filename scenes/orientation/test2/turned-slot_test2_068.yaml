# turned-slot_test2_068: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000077: agent_radius=0.140 bar=0.897x0.109 aspect=8.229 slot=0.159x0.683 yaw=1.101 room=2.792
# feasible by reference: reference: a way with grasp end+, 10 yaw step(s) of 2.5 deg (grid 0.020 m, 9802199 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.084 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 63.083 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 10 yaw step(s) of 2.5 deg (grid 0.020 m, 9802199 nodes expanded)
name: turned-slot_test2_068
bounds: [-1.546, -1.546, 1.546, 2.229]
robot: robots/disc_agent_yaw_r140.urdf
agent_start: [-1.023, 0.364]
object: {name: bar, shape: {box: [0.897, 0.109, 0.100]}, start: [0.561, 0.520, -1.101], mass: 0.3}
goal: {center: [-0.158, 1.530], size: [0.159, 0.100]}
obstacles:
  - {shape: {box: [2.992, 0.100, 0.300]}, pose: [-0.000, -1.446]}
  - {shape: {box: [0.100, 2.792, 0.300]}, pose: [1.446, 0.000]}
  - {shape: {box: [0.100, 2.792, 0.300]}, pose: [-1.446, 0.000]}
  - {shape: {box: [1.575, 0.783, 0.300]}, pose: [0.709, 1.787]}
  - {shape: {box: [1.259, 0.783, 0.300]}, pose: [-0.867, 1.787]}
  - {shape: {box: [0.159, 0.100, 0.300]}, pose: [-0.158, 2.129]}
