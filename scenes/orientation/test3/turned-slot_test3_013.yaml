# turned-slot_test3_013: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000013: agent_radius=0.240 bar=0.889x0.208 aspect=4.274 slot=0.258x0.729 yaw=0.627 room=3.164
# feasible by reference: reference: a way with grasp end-, 22 yaw step(s) of 2.5 deg (grid 0.020 m, 12304823 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.134 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 35.924 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end-, 22 yaw step(s) of 2.5 deg (grid 0.020 m, 12304823 nodes expanded)
name: turned-slot_test3_013
bounds: [-1.732, -1.732, 1.732, 2.461]
robot: robots/disc_agent_yaw_r240.urdf
agent_start: [-1.078, 0.271]
object: {name: bar, shape: {box: [0.889, 0.208, 0.100]}, start: [0.787, 0.382, 0.627], mass: 0.3}
goal: {center: [-0.533, 1.766], size: [0.258, 0.100]}
obstacles:
  - {shape: {box: [3.364, 0.100, 0.300]}, pose: [0.000, -1.632]}
  - {shape: {box: [0.100, 3.164, 0.300]}, pose: [-1.632, 0.000]}
  - {shape: {box: [0.100, 3.164, 0.300]}, pose: [1.632, 0.000]}
  - {shape: {box: [1.020, 0.829, 0.300]}, pose: [-1.172, 1.997]}
  - {shape: {box: [2.086, 0.829, 0.300]}, pose: [0.639, 1.997]}
  - {shape: {box: [0.258, 0.100, 0.300]}, pose: [-0.533, 2.361]}
