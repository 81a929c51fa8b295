# turned-slot_test3_067: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000071: agent_radius=0.100 bar=0.871x0.115 aspect=7.574 slot=0.165x0.674 yaw=-0.409 room=3.042
# feasible by reference: reference: a way with grasp side+ +0.25L, 45 yaw step(s) of 2.5 deg (grid 0.020 m, 3991573 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.088 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.050 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 23.434 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 45 yaw step(s) of 2.5 deg (grid 0.020 m, 3991573 nodes expanded)
name: turned-slot_test3_067
bounds: [-1.671, -1.671, 1.671, 2.345]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [1.319, 1.227]
object: {name: bar, shape: {box: [0.871, 0.115, 0.100]}, start: [-0.820, -1.111, 0.409], mass: 0.3}
goal: {center: [0.690, 1.659], size: [0.165, 0.100]}
obstacles:
  - {shape: {box: [3.242, 0.100, 0.300]}, pose: [-0.000, -1.571]}
  - {shape: {box: [0.100, 3.042, 0.300]}, pose: [1.571, 0.000]}
  - {shape: {box: [0.100, 3.042, 0.300]}, pose: [-1.571, 0.000]}
  - {shape: {box: [0.849, 0.774, 0.300]}, pose: [1.197, 1.908]}
  - {shape: {box: [2.229, 0.774, 0.300]}, pose: [-0.507, 1.908]}
  - {shape: {box: [0.165, 0.100, 0.300]}, pose: [0.690, 2.245]}
