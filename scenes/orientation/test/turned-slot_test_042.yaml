# turned-slot_test_042: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000047: agent_radius=0.230 bar=0.909x0.094 aspect=9.670 slot=0.132x0.682 yaw=-0.226 room=3.262
# feasible by reference: reference: a way with grasp end+, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 14024940 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.077 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 12.949 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 41 yaw step(s) of 2.5 deg (grid 0.020 m, 14024940 nodes expanded)
name: turned-slot_test_042
bounds: [-1.781, -1.781, 1.781, 2.463]
robot: robots/disc_agent_yaw_r230.urdf
agent_start: [1.086, 1.151]
object: {name: bar, shape: {box: [0.909, 0.094, 0.100]}, start: [-1.000, -0.057, 0.226], mass: 0.3}
goal: {center: [-0.801, 1.758], size: [0.132, 0.100]}
obstacles:
  - {shape: {box: [3.462, 0.100, 0.300]}, pose: [-0.000, -1.681]}
  - {shape: {box: [0.100, 3.262, 0.300]}, pose: [1.681, 0.000]}
  - {shape: {box: [0.100, 3.262, 0.300]}, pose: [-1.681, 0.000]}
  - {shape: {box: [2.466, 0.782, 0.300]}, pose: [0.498, 2.022]}
  - {shape: {box: [0.864, 0.782, 0.300]}, pose: [-1.299, 2.022]}
  - {shape: {box: [0.132, 0.100, 0.300]}, pose: [-0.801, 2.363]}
