# turned-slot_test_038: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000041: agent_radius=0.210 bar=1.163x0.200 aspect=5.815 slot=0.244x0.862 yaw=-0.602 room=4.022
# feasible by reference: reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 18678133 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.130 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 34.492 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 18678133 nodes expanded)
name: turned-slot_test_038
bounds: [-2.161, -3.023, 2.161, 2.161]
robot: robots/disc_agent_yaw_r210.urdf
agent_start: [-1.571, -0.675]
object: {name: bar, shape: {box: [1.163, 0.200, 0.100]}, start: [-0.460, 1.492, -0.602], mass: 0.3}
goal: {center: [0.240, -2.191], size: [0.244, 0.100]}
obstacles:
  - {shape: {box: [4.222, 0.100, 0.300]}, pose: [-0.000, 2.061]}
  - {shape: {box: [0.100, 4.022, 0.300]}, pose: [2.061, -0.000]}
  - {shape: {box: [0.100, 4.022, 0.300]}, pose: [-2.061, -0.000]}
  - {shape: {box: [1.749, 0.962, 0.300]}, pose: [1.237, -2.492]}
  - {shape: {box: [2.229, 0.962, 0.300]}, pose: [-0.997, -2.492]}
  - {shape: {box: [0.244, 0.100, 0.300]}, pose: [0.240, -2.923]}
