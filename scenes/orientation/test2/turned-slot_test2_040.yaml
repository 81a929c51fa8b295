# turned-slot_test2_040: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000045: agent_radius=0.100 bar=1.008x0.109 aspect=9.248 slot=0.149x0.738 yaw=-0.013 room=3.276
# feasible by reference: reference: a way with grasp side+ -0.25L, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 5062021 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.084 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 0.745 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ -0.25L, 36 yaw step(s) of 2.5 deg (grid 0.020 m, 5062021 nodes expanded)
name: turned-slot_test2_040
bounds: [-1.788, -1.788, 1.788, 2.526]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [-0.562, -0.648]
object: {name: bar, shape: {box: [1.008, 0.109, 0.100]}, start: [0.659, 0.864, -0.013], mass: 0.3}
goal: {center: [0.293, 1.772], size: [0.149, 0.100]}
obstacles:
  - {shape: {box: [3.476, 0.100, 0.300]}, pose: [0.000, -1.688]}
  - {shape: {box: [0.100, 3.276, 0.300]}, pose: [-1.688, 0.000]}
  - {shape: {box: [0.100, 3.276, 0.300]}, pose: [1.688, 0.000]}
  - {shape: {box: [1.957, 0.838, 0.300]}, pose: [-0.760, 2.057]}
  - {shape: {box: [1.371, 0.838, 0.300]}, pose: [1.053, 2.057]}
  - {shape: {box: [0.149, 0.100, 0.300]}, pose: [0.293, 2.426]}
