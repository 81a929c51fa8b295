# turned-slot_test_044: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000049: agent_radius=0.250 bar=0.761x0.131 aspect=5.809 slot=0.175x0.627 yaw=-0.863 room=2.948
# feasible by reference: reference: a way with grasp end+, 55 yaw step(s) of 2.5 deg (grid 0.020 m, 10953168 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.096 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.044 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 49.446 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 55 yaw step(s) of 2.5 deg (grid 0.020 m, 10953168 nodes expanded)
name: turned-slot_test_044
bounds: [-1.624, -1.624, 1.624, 2.251]
robot: robots/disc_agent_yaw_r250.urdf
agent_start: [0.403, 0.361]
object: {name: bar, shape: {box: [0.761, 0.131, 0.100]}, start: [-0.752, -0.326, 0.863], mass: 0.3}
goal: {center: [-0.565, 1.620], size: [0.175, 0.100]}
obstacles:
  - {shape: {box: [3.148, 0.100, 0.300]}, pose: [-0.000, -1.524]}
  - {shape: {box: [0.100, 2.948, 0.300]}, pose: [1.524, 0.000]}
  - {shape: {box: [0.100, 2.948, 0.300]}, pose: [-1.524, 0.000]}
  - {shape: {box: [2.052, 0.727, 0.300]}, pose: [0.548, 1.838]}
  - {shape: {box: [0.922, 0.727, 0.300]}, pose: [-1.113, 1.838]}
  - {shape: {box: [0.175, 0.100, 0.300]}, pose: [-0.565, 2.151]}
