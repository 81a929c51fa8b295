# turned-slot_test3_059: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000063: agent_radius=0.200 bar=0.844x0.171 aspect=4.936 slot=0.223x0.688 yaw=0.876 room=2.866
# feasible by reference: reference: a way with grasp end+, 56 yaw step(s) of 2.5 deg (grid 0.020 m, 8562451 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.116 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 50.191 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 56 yaw step(s) of 2.5 deg (grid 0.020 m, 8562451 nodes expanded)
name: turned-slot_test3_059
bounds: [-1.583, -2.271, 1.583, 1.583]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.654, 0.829]
object: {name: bar, shape: {box: [0.844, 0.171, 0.100]}, start: [-0.961, 0.077, -0.876], mass: 0.3}
goal: {center: [-0.664, -1.599], size: [0.223, 0.100]}
obstacles:
  - {shape: {box: [3.066, 0.100, 0.300]}, pose: [0.000, 1.483]}
  - {shape: {box: [0.100, 2.866, 0.300]}, pose: [-1.483, -0.000]}
  - {shape: {box: [0.100, 2.866, 0.300]}, pose: [1.483, -0.000]}
  - {shape: {box: [0.758, 0.788, 0.300]}, pose: [-1.154, -1.827]}
  - {shape: {box: [2.086, 0.788, 0.300]}, pose: [0.490, -1.827]}
  - {shape: {box: [0.223, 0.100, 0.300]}, pose: [-0.664, -2.171]}
