# turned-slot_test_015: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000016: agent_radius=0.200 bar=1.033x0.109 aspect=9.477 slot=0.159x0.751 yaw=0.167 room=3.224
# feasible by reference: reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 12862187 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.084 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 9.568 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 40 yaw step(s) of 2.5 deg (grid 0.020 m, 12862187 nodes expanded)
name: turned-slot_test_015
bounds: [-1.762, -2.513, 1.762, 1.762]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [1.068, 1.023]
object: {name: bar, shape: {box: [1.033, 0.109, 0.100]}, start: [-0.190, -0.326, -0.167], mass: 0.3}
goal: {center: [0.027, -1.746], size: [0.159, 0.100]}
obstacles:
  - {shape: {box: [3.424, 0.100, 0.300]}, pose: [0.000, 1.662]}
  - {shape: {box: [0.100, 3.224, 0.300]}, pose: [-1.662, -0.000]}
  - {shape: {box: [0.100, 3.224, 0.300]}, pose: [1.662, -0.000]}
  - {shape: {box: [1.660, 0.851, 0.300]}, pose: [-0.882, -2.038]}
  - {shape: {box: [1.606, 0.851, 0.300]}, pose: [0.909, -2.038]}
  - {shape: {box: [0.159, 0.100, 0.300]}, pose: [0.027, -2.413]}
