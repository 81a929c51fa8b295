# turned-slot_test3_057: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000061: agent_radius=0.100 bar=1.108x0.166 aspect=6.675 slot=0.224x0.817 yaw=0.092 room=3.318
# feasible by reference: reference: a way with grasp side+ +0.25L, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 3932190 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.113 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.058 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 5.271 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 38 yaw step(s) of 2.5 deg (grid 0.020 m, 3932190 nodes expanded)
name: turned-slot_test3_057
bounds: [-1.809, -1.809, 1.809, 2.626]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-0.081, 0.444]
object: {name: bar, shape: {box: [1.108, 0.166, 0.100]}, start: [-0.737, -0.667, 0.092], mass: 0.3}
goal: {center: [-0.829, 1.822], size: [0.224, 0.100]}
obstacles:
  - {shape: {box: [3.518, 0.100, 0.300]}, pose: [0.000, -1.709]}
  - {shape: {box: [0.100, 3.318, 0.300]}, pose: [-1.709, 0.000]}
  - {shape: {box: [0.100, 3.318, 0.300]}, pose: [1.709, 0.000]}
  - {shape: {box: [0.818, 0.917, 0.300]}, pose: [-1.350, 2.118]}
  - {shape: {box: [2.476, 0.917, 0.300]}, pose: [0.521, 2.118]}
  - {shape: {box: [0.224, 0.100, 0.300]}, pose: [-0.829, 2.526]}
