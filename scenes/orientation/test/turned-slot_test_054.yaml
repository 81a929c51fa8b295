# turned-slot_test_054: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000060: agent_radius=0.230 bar=0.720x0.131 aspect=5.496 slot=0.175x0.606 yaw=0.640 room=2.878
# feasible by reference: reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 10526084 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.096 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 36.669 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 10526084 nodes expanded)
name: turned-slot_test_054
bounds: [-1.589, -2.195, 1.589, 1.589]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [1.085, -0.727]
object: {name: bar, shape: {box: [0.720, 0.131, 0.100]}, start: [-0.782, -0.233, -0.640], mass: 0.3}
goal: {center: [-0.688, -1.585], size: [0.175, 0.100]}
obstacles:
  - {shape: {box: [3.078, 0.100, 0.300]}, pose: [0.000, 1.489]}
  - {shape: {box: [0.100, 2.878, 0.300]}, pose: [-1.489, -0.000]}
  - {shape: {box: [0.100, 2.878, 0.300]}, pose: [1.489, -0.000]}
  - {shape: {box: [0.764, 0.706, 0.300]}, pose: [-1.157, -1.792]}
  - {shape: {box: [2.140, 0.706, 0.300]}, pose: [0.469, -1.792]}
  - {shape: {box: [0.175, 0.100, 0.300]}, pose: [-0.688, -2.095]}
