# turned-slot_test2_024: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000027: agent_radius=0.240 bar=0.829x0.183 aspect=4.530 slot=0.229x0.687 yaw=-1.077 room=3.134
# feasible by reference: reference: a way with grasp end+, 11 yaw step(s) of 2.5 deg (grid 0.020 m, 12416371 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.122 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.046 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 61.708 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 11 yaw step(s) of 2.5 deg (grid 0.020 m, 12416371 nodes expanded)
name: turned-slot_test2_024
bounds: [-1.717, -1.717, 1.717, 2.404]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [0.110, 1.227]
object: {name: bar, shape: {box: [0.829, 0.183, 0.100]}, start: [-0.122, 0.495, -1.077], mass: 0.3}
goal: {center: [-0.661, 1.739], size: [0.229, 0.100]}
obstacles:
  - {shape: {box: [3.334, 0.100, 0.300]}, pose: [0.000, -1.617]}
  - {shape: {box: [0.100, 3.134, 0.300]}, pose: [-1.617, 0.000]}
  - {shape: {box: [0.100, 3.134, 0.300]}, pose: [1.617, 0.000]}
  - {shape: {box: [0.892, 0.787, 0.300]}, pose: [-1.221, 1.961]}
  - {shape: {box: [2.214, 0.787, 0.300]}, pose: [0.560, 1.961]}
  - {shape: {box: [0.229, 0.100, 0.300]}, pose: [-0.661, 2.304]}
