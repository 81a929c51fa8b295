# turned-slot_test3_070: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000075: agent_radius=0.240 bar=1.096x0.257 aspect=4.265 slot=0.289x0.857 yaw=0.092 room=3.722
# feasible by reference: reference: a way with grasp end+, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 17217787 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.159 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.032 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 5.271 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 17217787 nodes expanded)
name: turned-slot_test3_070
bounds: [-2.011, -2.011, 2.011, 2.868]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [0.532, 0.104]
object: {name: bar, shape: {box: [1.096, 0.257, 0.100]}, start: [-0.945, 0.996, 0.092], mass: 0.3}
goal: {center: [0.758, 2.070], size: [0.289, 0.100]}
obstacles:
  - {shape: {box: [3.922, 0.100, 0.300]}, pose: [0.000, -1.911]}
  - {shape: {box: [0.100, 3.722, 0.300]}, pose: [-1.911, 0.000]}
  - {shape: {box: [0.100, 3.722, 0.300]}, pose: [1.911, 0.000]}
  - {shape: {box: [2.575, 0.957, 0.300]}, pose: [-0.674, 2.340]}
  - {shape: {box: [1.059, 0.957, 0.300]}, pose: [1.432, 2.340]}
  - {shape: {box: [0.289, 0.100, 0.300]}, pose: [0.758, 2.768]}
