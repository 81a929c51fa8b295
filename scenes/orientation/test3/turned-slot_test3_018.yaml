# turned-slot_test3_018: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000018: agent_radius=0.170 bar=0.639x0.090 aspect=7.100 slot=0.126x0.545 yaw=0.268 room=2.408
# feasible by reference: reference: a way with grasp end-, 42 yaw step(s) of 2.5 deg (grid 0.020 m, 8728326 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.075 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.036 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 15.355 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 42 yaw step(s) of 2.5 deg (grid 0.020 m, 8728326 nodes expanded)
name: turned-slot_test3_018
bounds: [-1.354, -1.899, 1.354, 1.354]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-0.802, -0.448]
object: {name: bar, shape: {box: [0.639, 0.090, 0.100]}, start: [0.232, 0.203, 0.268], mass: 0.3}
goal: {center: [-0.580, -1.329], size: [0.126, 0.100]}
obstacles:
  - {shape: {box: [2.608, 0.100, 0.300]}, pose: [-0.000, 1.254]}
  - {shape: {box: [0.100, 2.408, 0.300]}, pose: [1.254, -0.000]}
  - {shape: {box: [0.100, 2.408, 0.300]}, pose: [-1.254, -0.000]}
  - {shape: {box: [1.821, 0.645, 0.300]}, pose: [0.394, -1.527]}
  - {shape: {box: [0.661, 0.645, 0.300]}, pose: [-0.974, -1.527]}
  - {shape: {box: [0.126, 0.100, 0.300]}, pose: [-0.580, -1.799]}
