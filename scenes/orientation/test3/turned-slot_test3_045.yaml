# turned-slot_test3_045: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000048: agent_radius=0.200 bar=0.815x0.097 aspect=8.402 slot=0.137x0.637 yaw=-0.011 room=3.092
# feasible by reference: reference: a way with grasp end-, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 7182601 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.079 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 0.630 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 7182601 nodes expanded)
name: turned-slot_test3_045
bounds: [-1.696, -1.696, 1.696, 2.333]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.463, 0.394]
object: {name: bar, shape: {box: [0.815, 0.097, 0.100]}, start: [0.739, -1.208, 0.011], mass: 0.3}
goal: {center: [0.061, 1.675], size: [0.137, 0.100]}
obstacles:
  - {shape: {box: [3.292, 0.100, 0.300]}, pose: [-0.000, -1.596]}
  - {shape: {box: [0.100, 3.092, 0.300]}, pose: [1.596, 0.000]}
  - {shape: {box: [0.100, 3.092, 0.300]}, pose: [-1.596, 0.000]}
  - {shape: {box: [1.517, 0.737, 0.300]}, pose: [0.888, 1.914]}
  - {shape: {box: [1.639, 0.737, 0.300]}, pose: [-0.827, 1.914]}
  - {shape: {box: [0.137, 0.100, 0.300]}, pose: [0.061, 2.233]}
