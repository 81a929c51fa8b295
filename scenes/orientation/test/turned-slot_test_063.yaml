# turned-slot_test_063: orientation test problem of `regrasp scenes --family turned-slot --set test`.
# turned-slot seed 1000069: agent_radius=0.100 bar=0.934x0.148 aspect=6.311 slot=0.186x0.721 yaw=0.593 room=3.042
# feasible by reference: reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 12754870 nodes expanded)
# needs a turn: a stick whose centre is in the goal (0.104 m or more inside the slot) has its upper half inside the slot, which fits the slot's width t + 0.038 m only near its axis (the half's width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts 33.976 deg from the wall, >= 25 deg off the axis
# reference: a way with grasp end+, 50 yaw step(s) of 2.5 deg (grid 0.020 m, 12754870 nodes expanded)
name: turned-slot_test_063
bounds: [-1.671, -2.392, 1.671, 1.671]
robot: robots/disc_agent_yaw_r100.urdf
agent_start: [0.780, 1.093]
object: {name: bar, shape: {box: [0.934, 0.148, 0.100]}, start: [0.474, -0.707, -0.593], mass: 0.3}
goal: {center: [-0.682, -1.675], size: [0.186, 0.100]}
obstacles:
  - {shape: {box: [3.242, 0.100, 0.300]}, pose: [0.000, 1.571]}
  - {shape: {box: [0.100, 3.042, 0.300]}, pose: [-1.571, -0.000]}
  - {shape: {box: [0.100, 3.042, 0.300]}, pose: [1.571, -0.000]}
  - {shape: {box: [0.846, 0.821, 0.300]}, pose: [-1.198, -1.932]}
  - {shape: {box: [2.210, 0.821, 0.300]}, pose: [0.516, -1.932]}
  - {shape: {box: [0.186, 0.100, 0.300]}, pose: [-0.682, -2.292]}
