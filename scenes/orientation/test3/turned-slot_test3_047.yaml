# turned-slot_test3_047: orientation test3 problem of `regrasp scenes --family turned-slot --set test3`.
# turned-slot seed 3000050: agent_radius=0.200 bar=1.177x0.202 aspect=5.827 slot=0.254x0.870 yaw=-0.961 room=3.996
# feasible by reference: reference: a way with grasp end+, 14 yaw step(s) of 2.5 deg (grid 0.020 m, 20290100 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.131 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.052 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 55.061 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 14 yaw step(s) of 2.5 deg (grid 0.020 m, 20290100 nodes expanded)
name: turned-slot_test3_047
bounds: [-2.148, -3.018, 2.148, 2.148]
robot: robots/disc_agent_yaw_r200.urdf
agent_start: [0.479, -1.668]
object: {name: bar, shape: {box: [1.177, 0.202, 0.100]}, start: [-0.317, -0.610, 0.961], mass: 0.3}
goal: {center: [-0.031, -2.179], size: [0.254, 0.100]}
obstacles:
  - {shape: {box: [4.196, 0.100, 0.300]}, pose: [0.000, 2.048]}
  - {shape: {box: [0.100, 3.996, 0.300]}, pose: [-2.048, -0.000]}
  - {shape: {box: [0.100, 3.996, 0.300]}, pose: [2.048, -0.000]}
  - {shape: {box: [1.940, 0.970, 0.300]}, pose: [-1.128, -2.483]}
  - {shape: {box: [2.002, 0.970, 0.300]}, pose: [1.097, -2.483]}
  - {shape: {box: [0.254, 0.100, 0.300]}, pose: [-0.031, -2.918]}
