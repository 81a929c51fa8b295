# turned-slot_test2_042: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000047: agent_radius=0.190 bar=0.675x0.089 aspect=7.584 slot=0.129x0.563 yaw=-0.188 room=2.590
# feasible by reference: reference: a way with grasp end+, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 8384241 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.075 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.040 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 10.772 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 32 yaw step(s) of 2.5 deg (grid 0.020 m, 8384241 nodes expanded)
name: turned-slot_test2_042
bounds: [-1.445, -1.445, 1.445, 2.008]
robot: robots/disc_agent_yaw_r190.urdf
agent_start: [-0.852, 0.888]
object: {name: bar, shape: {box: [0.675, 0.089, 0.100]}, start: [-0.058, 0.552, -0.188], mass: 0.3}
goal: {center: [0.450, 1.420], size: [0.129, 0.100]}
obstacles:
  - {shape: {box: [2.790, 0.100, 0.300]}, pose: [0.000, -1.345]}
  - {shape: {box: [0.100, 2.590, 0.300]}, pose: [-1.345, 0.000]}
  - {shape: {box: [0.100, 2.590, 0.300]}, pose: [1.345, 0.000]}
  - {shape: {box: [1.781, 0.663, 0.300]}, pose: [-0.505, 1.627]}
  - {shape: {box: [0.881, 0.663, 0.300]}, pose: [0.955, 1.627]}
  - {shape: {box: [0.129, 0.100, 0.300]}, pose: [0.450, 1.908]}
