# turned-slot_test_034: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000037: agent_radius=0.170 bar=0.679x0.165 aspect=4.115 slot=0.215x0.603 yaw=-0.067 room=2.556
# feasible by reference: reference: a way with grasp end+, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 8207431 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.113 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 3.839 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 37 yaw step(s) of 2.5 deg (grid 0.020 m, 8207431 nodes expanded)
name: turned-slot_test_034
bounds: [-1.428, -1.428, 1.428, 2.031]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-0.334, -0.357]
object: {name: bar, shape: {box: [0.679, 0.165, 0.100]}, start: [-0.419, 0.640, 0.067], mass: 0.3}
goal: {center: [-0.257, 1.441], size: [0.215, 0.100]}
obstacles:
  - {shape: {box: [2.756, 0.100, 0.300]}, pose: [-0.000, -1.328]}
  - {shape: {box: [0.100, 2.556, 0.300]}, pose: [1.328, 0.000]}
  - {shape: {box: [0.100, 2.556, 0.300]}, pose: [-1.328, 0.000]}
  - {shape: {box: [1.528, 0.703, 0.300]}, pose: [0.614, 1.630]}
  - {shape: {box: [1.014, 0.703, 0.300]}, pose: [-0.871, 1.630]}
  - {shape: {box: [0.215, 0.100, 0.300]}, pose: [-0.257, 1.931]}
