# turned-slot_test_056: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000062: agent_radius=0.170 bar=1.060x0.142 aspect=7.465 slot=0.196x0.781 yaw=0.950 room=3.600
# feasible by reference: reference: a way with grasp end+, 14 yaw step(s) of 2.5 deg (grid 0.020 m, 17408515 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.101 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.054 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 54.431 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 14 yaw step(s) of 2.5 deg (grid 0.020 m, 17408515 nodes expanded)
name: turned-slot_test_056
bounds: [-1.950, -2.731, 1.950, 1.950]
robot: robots/disc_agent_yaw_r170.urdf
agent_start: [-0.298, -1.073]
object: {name: bar, shape: {box: [1.060, 0.142, 0.100]}, start: [0.445, -0.762, 0.950], mass: 0.3}
goal: {center: [-0.358, -1.951], size: [0.196, 0.100]}
obstacles:
  - {shape: {box: [3.800, 0.100, 0.300]}, pose: [-0.000, 1.850]}
  - {shape: {box: [0.100, 3.600, 0.300]}, pose: [1.850, -0.000]}
  - {shape: {box: [0.100, 3.600, 0.300]}, pose: [-1.850, -0.000]}
  - {shape: {box: [2.160, 0.881, 0.300]}, pose: [0.820, -2.241]}
  - {shape: {box: [1.444, 0.881, 0.300]}, pose: [-1.178, -2.241]}
  - {shape: {box: [0.196, 0.100, 0.300]}, pose: [-0.358, -2.631]}
