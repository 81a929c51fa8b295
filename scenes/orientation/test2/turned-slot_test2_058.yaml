# turned-slot_test2_058: orientation test2 problem of `regrasp scenes --family turned-slot --set test2`.
# turned-slot seed 2000065: agent_radius=0.130 bar=1.037x0.111 aspect=9.342 slot=0.155x0.754 yaw=-0.139 room=3.472
# feasible by reference: reference: a way with grasp side+ +0.25L, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 5048619 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.085 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 7.964 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp side+ +0.25L, 39 yaw step(s) of 2.5 deg (grid 0.020 m, 5048619 nodes expanded)
name: turned-slot_test2_058
bounds: [-1.886, -2.640, 1.886, 1.886]
robot: robots/disc_agent_yaw_r130.urdf
agent_start: [-1.300, -0.231]
object: {name: bar, shape: {box: [1.037, 0.111, 0.100]}, start: [-0.081, -0.014, -0.139], mass: 0.3}
goal: {center: [-0.783, -1.871], size: [0.155, 0.100]}
obstacles:
  - {shape: {box: [3.672, 0.100, 0.300]}, pose: [-0.000, 1.786]}
  - {shape: {box: [0.100, 3.472, 0.300]}, pose: [1.786, -0.000]}
  - {shape: {box: [0.100, 3.472, 0.300]}, pose: [-1.786, -0.000]}
  - {shape: {box: [2.542, 0.854, 0.300]}, pose: [0.565, -2.163]}
  - {shape: {box: [0.976, 0.854, 0.300]}, pose: [-1.348, -2.163]}
  - {shape: {box: [0.155, 0.100, 0.300]}, pose: [-0.783, -2.540]}
