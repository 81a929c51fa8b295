# turned-slot_test3_030: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000032: agent_radius=0.110 bar=1.008x0.114 aspect=8.842 slot=0.162x0.741 yaw=0.726 room=3.138
# feasible by reference: reference: a way with grasp side+ +0.25L, 52 yaw step(s) of 2.5 deg (grid 0.020 m, 3839627 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.087 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.048 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 41.597 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 52 yaw step(s) of 2.5 deg (grid 0.020 m, 3839627 nodes expanded)
name: turned-slot_test3_030
bounds: [-1.719, -2.460, 1.719, 1.719]
robot: robots/disc_agent_yaw_r110.urdf
agent_start: [0.809, 0.010]
object: {name: bar, shape: {box: [1.008, 0.114, 0.100]}, start: [0.240, 0.389, -0.726], mass: 0.3}
goal: {center: [0.151, -1.706], size: [0.162, 0.100]}
obstacles:
  - {shape: {box: [3.338, 0.100, 0.300]}, pose: [0.000, 1.619]}
  - {shape: {box: [0.100, 3.138, 0.300]}, pose: [-1.619, -0.000]}
  - {shape: {box: [0.100, 3.138, 0.300]}, pose: [1.619, -0.000]}
  - {shape: {box: [1.739, 0.841, 0.300]}, pose: [-0.800, -1.990]}
  - {shape: {box: [1.437, 0.841, 0.300]}, pose: [0.951, -1.990]}
  - {shape: {box: [0.162, 0.100, 0.300]}, pose: [0.151, -2.360]}
